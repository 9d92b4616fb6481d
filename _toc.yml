# Table of contents: one chapter per textbook section and per exercise.
format: jb-book
root: book/intro
parts:
  - caption: Sections
    chapters:
      - file: book/sections/5-1-conservative-oscillator
      - file: book/sections/5-2-dissipative-oscillator
      - file: book/sections/5-3-self-excited-oscillator
      - file: book/sections/5-4-weak-and-strong-dissipation
  - caption: Exercises
    chapters:
      - file: book/exercises/exercise-5-01
      - file: book/exercises/exercise-5-02
      - file: book/exercises/exercise-5-03
      - file: book/exercises/exercise-5-04
      - file: book/exercises/exercise-5-05
      - file: book/exercises/exercise-5-06
      - file: book/exercises/exercise-5-07
      - file: book/exercises/exercise-5-08
      - file: book/exercises/exercise-5-09
      - file: book/exercises/exercise-5-10
      - file: book/exercises/exercise-5-11
      - file: book/exercises/exercise-5-12
  - caption: About this book
    chapters:
      - file: book/instructors
      - file: book/coverage
      - file: book/errata
