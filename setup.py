"""Packaging glue: the top-level prolog/ and domains/ folders travel inside the wheel."""

from setuptools import find_packages, setup

setup(packages=find_packages(include=["pyrelrl", "pyrelrl.*"])
      + ["pyrelrl._data.prolog", "pyrelrl._data.domains"])
