# The students' environment on conda (conda-forge): what `make lab` / `pip install -e .` installs.
#   conda env create -f environment.yml && conda activate kinlab
#   jupyter lab notebooks/00_start_here.ipynb
# repo2docker (Binder, JupyterHub images) builds the class image from this file (README, "For
# instructors"). The list mirrors pyproject.toml's `dependencies` (conda-forge calls jupyterlab-rise
# `jupyterlab_rise` and jupyter-core `jupyter_core`); the tools for tests, benchmarks, notebook
# maintenance, browser tests and the static site are in environment-dev.yml. tests/test_packaging.py
# checks that the files agree.
name: kinlab
channels:
  - conda-forge
dependencies:
  - python >=3.10
  - pip
  - numpy >=2.1,<2.5
  - sympy >=1.14,<1.15
  - matplotlib >=3.9,<3.12
  - pillow >=10.4
  - ipython >=8.18,<10
  - ipywidgets >=8.1,<8.2
  - ipykernel >=6.29,<8
  - jupyterlab >=4.2,<5
  - jupyterlab_rise >=0.42,<0.50
  - jupyter_core >=5.7,<6
  - nbformat >=5.10,<6
  - nbclient >=0.10,<0.12
  - nbconvert >=7.16,<8
  - packaging >=24
  - tqdm >=4.66,<5
  - pip:
      - -e .
