# The developers' tools on conda (conda-forge), added to the students' environment of environment.yml:
#   conda env create -f environment.yml && conda env update -n kinlab -f environment-dev.yml
#   conda activate kinlab && make test
# The list mirrors pyproject.toml's extras test, bench, dev, browser and site (conda-forge calls
# numpy-quaternion `quaternion`); tests/test_packaging.py checks that the files agree. The instructors'
# extras `grade` (nbgrader) and `binder` (repo2docker) are left out: `make grade-env` installs them.
name: kinlab
channels:
  - conda-forge
dependencies:
  # extra: test (tomli only matters on Python 3.10, which has no tomllib)
  - pytest >=8.3,<10
  - pytest-xdist >=3.6,<4
  - hypothesis >=6.100,<7
  - scipy >=1.14,<2
  - nbval >=0.11,<0.12
  - tomli >=2.0
  # extra: bench
  - quaternion >=2024.0,<2026
  # extra: dev (the notebook git filter, `make notebooks`, `make lint`)
  - nbstripout >=0.8,<0.10
  - ruff >=0.15,<0.20
  - numpydoc >=1.8,<2
  # extra: browser (the browser tests also need Debian's chromium or another Chromium)
  - playwright >=1.50,<2
  # extra: site (MathJax for the offline static pages of `make html` / `make slides`)
  - jupyter-server-mathjax >=0.2.6,<0.3
