# Table of contents (Jupyter Book 1); paths relative to the top level, no extension
format: jb-book
root: book/preface
parts:
  - caption: "Paper 1: a wave model for the tyre belt"
    chapters:
      - file: book/regimes
      - file: book/equations_of_motion
      - file: book/dispersion
      - file: book/mobility
      - file: book/crossbelt
      - file: book/plate
      - file: book/measurement
  - caption: "Paper 2: radial force transmission to the hub"
    chapters:
      - file: book/sidewall_static
      - file: book/sidewall_dynamic
      - file: book/coupled
      - file: book/tyre_test
      - file: book/ring
      - file: book/whole_model
  - caption: Exercises
    chapters:
      - file: exercises/regimes
      - file: exercises/equations_of_motion
      - file: exercises/dispersion
      - file: exercises/mobility
      - file: exercises/crossbelt
      - file: exercises/plate
      - file: exercises/measurement
      - file: exercises/sidewall_static
      - file: exercises/sidewall_dynamic
      - file: exercises/coupled
      - file: exercises/tyre_test
      - file: exercises/ring
      - file: exercises/whole_model
  - caption: Appendices
    chapters:
      - file: book/nomenclature
      - file: book/errata
      - file: book/audit
      - file: book/claims
      - file: book/references
