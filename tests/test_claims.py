"""Every table of measured numbers in README.md and models/*/README.md is rendered from the
committed JSON it came from (``benchmarks/readme_tables.py``), and no table outside those
blocks quotes a number."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import readme_tables  # noqa: E402

NUMBER = re.compile(r"(?<![\w.−-])[−-]?\d+(?:[.,]\d+)*(?![\w])")


def _tables_outside_blocks(text: str) -> list[tuple[int, str]]:
    """(line number, line) of every table row outside the rendered blocks, header rows included."""
    outside = readme_tables.BLOCK.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    return [(i + 1, line) for i, line in enumerate(outside.splitlines()) if line.lstrip().startswith("|")]


def _quoted_numbers(row: str) -> list[str]:
    """Numbers in a table row's prose: images, code spans and link targets left out."""
    row = re.sub(r"!\[[^\]]*\]\([^)]*\)", "", row)
    row = re.sub(r"`[^`]*`", "", row)
    row = re.sub(r"\]\([^)]*\)", "]", row)
    return NUMBER.findall(row)


@pytest.mark.parametrize("path", readme_tables.documents(), ids=lambda p: str(p.relative_to(ROOT)))
def test_every_table_block_is_its_json_rendered(path):
    text = path.read_text()
    assert readme_tables.rendered(text, readme_tables.renderers()) == text, (
        f"{path.relative_to(ROOT)}: a table differs from its JSON; run python benchmarks/readme_tables.py")


@pytest.mark.parametrize("path", readme_tables.documents(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_table_quotes_numbers_outside_the_rendered_blocks(path):
    stray = [(n, line) for n, line in _tables_outside_blocks(path.read_text()) if _quoted_numbers(line)]
    assert not stray, f"{path.relative_to(ROOT)}: table rows with numbers not rendered from JSON: {stray[:3]}"


def test_the_front_page_and_every_model_readme_carry_their_blocks():
    names = set()
    for path in readme_tables.documents():
        names |= {m.group("name") for m in readme_tables.BLOCK.finditer(path.read_text())}
    assert set(readme_tables.renderers()) <= names


def test_editing_one_number_in_a_block_is_caught():
    """The check is not vacuous: one digit changed in the front page's shipped table fails it."""
    text = (ROOT / "README.md").read_text()
    block = next(m for m in readme_tables.BLOCK.finditer(text) if m.group("name") == "shipped")
    body = block.group("body")
    digit = re.search(r"\d", body)
    edited = body[:digit.start()] + str((int(digit.group()) + 1) % 10) + body[digit.end():]
    tampered = text[:block.start("body")] + edited + text[block.end("body"):]
    assert readme_tables.rendered(tampered, readme_tables.renderers()) != tampered
    assert readme_tables.rendered(tampered, readme_tables.renderers()) == text
