"""The Python code blocks of python/README.md, docs/PYTHON.md and the main README (its tour's
Python step), run as written (from the repository root)."""

import re

import pytest

from conftest import REPO


def _blocks(text):
    return re.findall(r"```python\n(.*?)```", text, re.S)


BLOCKS = _blocks((REPO / "python/README.md").read_text())
_main = _blocks((REPO / "README.md").read_text())
_docs = _blocks((REPO / "docs/PYTHON.md").read_text())
BLOCKS += _main + _docs


def test_readme_has_examples():
    assert len(BLOCKS) >= 6
    assert len(_main) >= 1, "the main README's tour drives a run from Python"


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_block(index, monkeypatch):
    monkeypatch.chdir(REPO)
    exec(compile(BLOCKS[index], f"README block {index}", "exec"), {})
