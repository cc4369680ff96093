"""Packaging glue: the top-level prolog/ and domains/ folders travel inside the wheel, with
the large Q-tables of shipped policies gzipped (pyrelrl.learn.policy.load_tables reads
either form; the repository keeps qtable.json as plain text, so that its diffs stay readable).
"""

import gzip
from pathlib import Path

from setuptools import find_packages, setup
from setuptools.command.build_py import build_py

GZIP_ABOVE = 1_000_000  # bytes: only KRK's shipped policy (7.1 MB, 152 KB gzipped) is this big


class BuildPy(build_py):
    """build_py, then every large ``qtable.json`` of the built domains replaced by
    ``qtable.json.gz`` (an editable install builds nothing: it reads the checkout)."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        domains = Path(self.build_lib, "pyrelrl", "_data", "domains")
        for table in domains.glob("**/qtable.json"):
            if table.stat().st_size > GZIP_ABOVE:
                packed = table.with_name(table.name + ".gz")
                # mtime=0: the same table always gives the same bytes (reproducible wheels).
                packed.write_bytes(gzip.compress(table.read_bytes(), mtime=0))
                table.unlink()


setup(
    packages=find_packages(include=["pyrelrl", "pyrelrl.*"])
    + ["pyrelrl._data.prolog", "pyrelrl._data.domains"],
    cmdclass={"build_py": BuildPy},
)
