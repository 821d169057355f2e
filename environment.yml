# Conda (conda-forge) alternative to `make lab` / `make test`:
#   conda env create -f environment.yml && conda activate kinlab
#   jupyter lab notebooks/00_start_here.ipynb
# The package list mirrors pyproject.toml (dependencies plus the test, bench, dev, browser and site extras;
# conda-forge calls numpy-quaternion `quaternion` and jupyterlab-rise `jupyterlab_rise`);
# tests/test_packaging.py checks that the two agree. The instructors' extras `grade` (nbgrader) and
# `binder` (repo2docker) are left out on purpose: repo2docker (Binder, JupyterHub images) builds the
# students' environment from this file (README, "For instructors"); `make grade-env` installs them.
name: kinlab
channels:
  - conda-forge
dependencies:
  - python >=3.10
  - pip
  - numpy >=2.1,<2.5
  - sympy >=1.14,<1.15
  - matplotlib >=3.9,<3.12
  - ipywidgets >=8.1,<8.2
  - ipykernel >=6.29,<8
  - jupyterlab >=4.2,<5
  - jupyterlab_rise >=0.42,<0.50
  - nbconvert >=7.16,<8
  - nbformat >=5.10,<6
  - nbval >=0.11,<0.12
  - tqdm >=4.66,<5
  # extra: test
  - pytest >=8.3,<10
  - pytest-xdist >=3.6,<4
  - hypothesis >=6.100,<7
  - scipy >=1.14,<2
  # extra: bench
  - quaternion >=2024.0,<2026
  # extra: dev
  - nbstripout >=0.8,<0.10
  # extra: browser (the browser tests also need Debian's chromium or another Chromium)
  - playwright >=1.50,<2
  # extra: site (MathJax for the offline static pages of `make html` / `make slides`)
  - jupyter-server-mathjax >=0.2.6,<0.3
  - pip:
      - -e .
