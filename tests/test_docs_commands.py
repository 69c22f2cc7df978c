"""Every command the README and docs/ show parses with its script's own parser, and names
config, recipe and model folders that exist (so the documentation cannot drift from the flags)."""

import argparse
import re
import runpy
import shlex
import sys
from pathlib import Path

import pytest

from training import recipes

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "docs" / "history").glob("*.md")),
         *sorted((ROOT / "models").glob("*/README.md"))]
PLACEHOLDER = re.compile(r"<[^>]+>|\bRUN\b|\bCKPT_DIR\b|\.\.\.|…|\bW\b|\bN\b|\bH\b|\bSEED\b")


class _Parsed(Exception):
    """Raised instead of running the script once its arguments parsed."""


def commands(page: Path) -> list[str]:
    """``python <script> ...`` lines of the page's fenced code blocks (continuations joined) and
    inline code spans, without the ones that hold placeholders."""
    text = page.read_text()
    found, prose, block, language = [], [], None, ""
    for line in text.splitlines():
        if line.startswith("```"):
            if block is None:
                block, language = [], line[3:].strip()
            else:
                if language in ("", "bash", "sh"):
                    for command in "\n".join(block).replace("\\\n", " ").splitlines():
                        if command.strip().startswith("python "):
                            found.append(command.strip())
                block = None
        elif block is not None:
            block.append(line)
        else:
            prose.append(line)
    prose = "\n".join(prose)
    found += [m.strip() for m in re.findall(r"`(python [^`]+)`", prose.replace("\n", " "))]
    return [c for c in found if not PLACEHOLDER.search(c)]


ALL = [(page.relative_to(ROOT).as_posix(), c) for page in PAGES for c in commands(page)]


def test_the_pages_show_commands():
    assert len(ALL) > 40
    assert any("--recipe" in c for _, c in ALL)


HISTORY = "docs/history/runs.md"
"""Names files as they were (deleted configs and wip/ folders): its commands are only parsed."""


@pytest.mark.parametrize("page, command", ALL, ids=[f"{p}:{c[:60]}" for p, c in ALL])
def test_documented_command_parses(page, command, monkeypatch):
    words = shlex.split(command, comments=True)
    while words and words[-1] in ("&", "&&"):
        words.pop()
    if words[1] == "-m":
        module = words[2]
        if not (ROOT / module.split(".")[0]).is_dir():
            pytest.skip(f"{module} is not a module of this project")
        target, argv = (ROOT / module.replace(".", "/")).with_suffix(".py"), words[3:]
    else:
        target, argv = ROOT / words[1], words[2:]
    assert target.is_file(), f"{page}: {target.relative_to(ROOT)} does not exist"
    if "argparse" not in target.read_text():
        assert not argv, f"{page}: `{command}` passes arguments to a script that takes none"
        return
    original = argparse.ArgumentParser.parse_args

    def parse_only(self, args=None, namespace=None):
        raise _Parsed(original(self, args, namespace))

    monkeypatch.setattr(argparse.ArgumentParser, "parse_args", parse_only)
    monkeypatch.setattr(sys, "argv", [str(target), *argv])
    monkeypatch.syspath_prepend(str(ROOT))
    monkeypatch.chdir(ROOT)
    with pytest.raises(_Parsed) as parsed:
        try:
            runpy.run_path(str(target), run_name="__main__")
        except SystemExit as exit_:
            pytest.fail(f"{page}: `{command}` does not parse (exit {exit_.code})")
    args = vars(parsed.value.args[0])
    if page == HISTORY:
        return
    for key in ("config", "recipe"):
        values = args.get(key)
        for value in (values if isinstance(values, list) else [values]):
            if value is not None and recipes.is_stage_spec(value):
                recipes.stage_config_of(ROOT / str(value))  # RecipeError names a missing stage
            elif value is not None:
                assert (ROOT / value).is_file(), f"{page}: `{command}` names {value}, which does not exist"
    for value in [args.get("run_dir"), args.get("run"), *(args.get("policy") or []), args.get("init_from")]:
        if value is not None and str(value).startswith("models/"):
            assert (ROOT / value).is_dir(), f"{page}: `{command}` names {value}, which does not exist"
