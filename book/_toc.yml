format: jb-book
root: intro
options:
  numbered: true
chapters:
  - file: notebooks/01_rotation_schemes
  - file: notebooks/02_attitude_residuals
  - file: notebooks/03_velocity_errors
  - file: notebooks/04_navigation_simulation
  - file: notebooks/05_error_budget
  - file: notebooks/06_scheme_design
  - file: notebooks/07_emulated_experiment
  - file: notebooks/08_robust_verdicts
  - file: notebooks/09_designing_for_navigation_error
  - file: notebooks/10_claims_scorecard
  - file: paper_map
  - file: conventions
  - file: glossary
