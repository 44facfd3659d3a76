"""The technique documentation: generated tables up to date, one page per technique, no
broken relative links or images (docs/techniques/, README.md)."""
from __future__ import annotations

import importlib.util
import re
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote

import pytest

from toonflect_harness import techniques

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "scripts" / "gen_docs.py"
PAGES = ROOT / "docs" / "techniques"

LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE = re.compile(r"^```.*?^```", re.M | re.S)
INLINE_CODE = re.compile(r"`[^`\n]*`")


def load_gen():
    spec = importlib.util.spec_from_file_location("gen_docs", GEN)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_generated_docs_are_current():
    p = subprocess.run([sys.executable, str(GEN), "--check"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, f"stale generated docs (run .venv/bin/python scripts/gen_docs.py):\n{p.stdout}{p.stderr}"


def technique_modules() -> list[str]:
    d = ROOT / "harness" / "toonflect_harness" / "techniques"
    return sorted(p.stem for p in d.glob("*.py") if not p.stem.startswith("_"))


def test_every_technique_has_a_page():
    names = technique_modules()
    assert names == sorted(techniques.REGISTRY), "technique modules and REGISTRY disagree"
    missing = [n for n in names if not (PAGES / f"{n}.md").is_file()]
    assert not missing, f"no docs/techniques/<name>.md for: {', '.join(missing)}"
    index = (PAGES / "README.md").read_text(encoding="utf-8")
    for n in names:
        assert f"]({n}.md)" in index, f"docs/techniques/README.md does not link {n}.md"


def links(path: Path) -> list[str]:
    text = INLINE_CODE.sub("", FENCE.sub("", path.read_text(encoding="utf-8")))
    return LINK.findall(text)


def doc_files() -> list[Path]:
    return [ROOT / "README.md", *sorted(PAGES.glob("*.md"))]


@pytest.mark.parametrize("path", doc_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_resolve(path):
    bad = []
    for target in links(path):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("#"):
            continue                                   # http:, mailto:, in-page anchors
        rel = unquote(target.split("#", 1)[0])
        if not (path.parent / rel).exists():
            bad.append(target)
    assert not bad, f"{path.relative_to(ROOT)}: links to missing files: {', '.join(bad)}"


def test_pages_show_a_golden_image():
    for n in techniques.REGISTRY:
        imgs = [t for t in links(PAGES / f"{n}.md") if t.endswith(".png")]
        assert any("tests/golden/" in t and "/vulkan-spirv/" in t for t in imgs), f"{n}.md shows no golden image"


def test_check_names_a_stale_file_and_regenerating_keeps_prose(tmp_path, monkeypatch, capsys):
    gen = load_gen()
    pages = tmp_path / "techniques"
    shutil.copytree(PAGES, pages)
    scenes = tmp_path / "scenes.md"
    shutil.copy(ROOT / "docs" / "scenes.md", scenes)
    monkeypatch.setattr(gen, "PAGES", pages)
    monkeypatch.setattr(gen, "INDEX_MD", pages / "README.md")
    monkeypatch.setattr(gen, "SCENES_MD", scenes)
    assert gen.main(["--check"]) == 0

    page = pages / "toon.md"
    text = page.read_text(encoding="utf-8")
    edited = text.replace("| `ramp` |", "| `rampe` |", 1).replace("## Parameters", "## Parameters\n\nHand-written.", 1)
    assert edited != text
    page.write_text(edited, encoding="utf-8")
    capsys.readouterr()
    assert gen.main(["--check"]) == 1
    assert "toon.md: stale" in capsys.readouterr().err

    assert gen.main([]) == 0
    assert gen.main(["--check"]) == 0
    out = page.read_text(encoding="utf-8")
    assert "| `ramp` |" in out and "`rampe`" not in out and "Hand-written." in out


def test_missing_region_is_an_error(tmp_path, monkeypatch, capsys):
    gen = load_gen()
    pages = tmp_path / "techniques"
    shutil.copytree(PAGES, pages)
    monkeypatch.setattr(gen, "PAGES", pages)
    monkeypatch.setattr(gen, "INDEX_MD", pages / "README.md")
    page = pages / "water.md"
    page.write_text(re.sub(r"<!-- generated:variants -->.*?<!-- /generated:variants -->\n", "",
                           page.read_text(encoding="utf-8"), flags=re.S), encoding="utf-8")
    assert gen.main(["--check"]) == 1
    assert "no generated region 'variants'" in capsys.readouterr().err
