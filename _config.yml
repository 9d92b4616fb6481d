# Jupyter Book 1 configuration (see requirements.txt for why not Jupyter Book 2).
title: "Autonomous Single Oscillator: an executable companion"
author: "The oscillators companion team"
copyright: "2026"
logo: ""
only_build_toc_files: true

# Stray markdown (READMEs, pytest caches, the virtual environment) must not be read as
# pages, or `-W` turns "document isn't included in any toctree" into a build failure.
exclude_patterns:
  - .venv
  - .venv/**
  - .pytest_cache
  - _build
  - _student
  - "**/.ipynb_checkpoints"
  - README.md
  - benchmarks
  - tests
  - oscillators

# Every notebook is executed on every build: every figure and number is regenerated.
# `make book` passes -W -n --keep-going, so a failing cell fails the build.
execute:
  execute_notebooks: force
  timeout: 120
  allow_errors: false
  stderr_output: show
  exclude_patterns: []

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution

bibtex_bibfiles:
  - book/references.bib

repository:
  # Where the course hosts this repository (used by the launch and repository buttons).
  # Set it to your own fork before publishing the HTML.
  url: https://github.com/oscillators-companion/autonomous-single-oscillator
  path_to_book: ""
  branch: main

launch_buttons:
  notebook_interface: jupyterlab
  colab_url: "https://colab.research.google.com"
  binderhub_url: ""
  thebe: false

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx_proof
    - oscillators.sphinxext
    # MathJax 3 served from _static (the pages must render with the network off)
    - sphinx-mathjax-offline
  config:
    # The explorers' widget views are not embedded in the static pages (their cells are
    # tagged remove-output; they need a live kernel), so require.js and the widget manager
    # are not loaded from a CDN.
    nb_ipywidgets_js: {}
    # figures are drawn on white: keep the light theme (also avoids the theme's console
    # error "Got invalid theme mode" on a first visit)
    html_context:
      default_mode: light
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    numfig: true
    bibtex_reference_style: author_year
    suppress_warnings: ["mystnb.unknown_mime_type"]
