# Table of contents: one chapter per textbook section and per exercise.
format: jb-book
root: book/intro
parts:
  - caption: Sections
    chapters:
      - file: book/sections/5-1-conservative-oscillator
  - caption: About this book
    chapters:
      - file: book/coverage
