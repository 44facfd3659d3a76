"""Every measurement a doc quotes comes from a generated figure file (issue 9: a hand-typed
figure cannot drift).

The rule, for README.md and docs/**/*.md except docs/figures/ (the generated files):
- A *measurement* is a number followed by a unit of time, speed, share, memory or error:
  `ms`, `µs`, `us`, `ns`, `s`, `sec`, `second(s)`, `min`, `minute(s)`, `h`, `hour(s)`, `fps`,
  `%`, `MiB`, `GiB`, `KiB`, `MB`, `GB`, `KB`, `ulp(s)`, and a speed ratio `x` / `×` written
  against the number (`15.1x`, `5 ×` is not one; `1920 x 1080`, `4 × 4` and `3x3` are
  sizes, not ratios). An approximate number (`~80 ms`, `about 80 ms`) and both ends of a
  range (`2-6 ms`, `4 to 6 minutes`) count.
- Text in code (fenced blocks and `inline code`) is not prose and is not scanned.
- A measurement passes when that number, as written (same digits and decimals), appears in a
  docs/figures/*.md file that the same doc links. So a doc either links the figure it quotes
  or does not type the number at all.
- Not measurements, exempt by how they are written, not by a list:
  - a goal or a bound: the number follows one of `goal` (anywhere earlier in its sentence),
    `at least`, `at most`, `no more than`, `under`, `below`, `less than`, `more than`,
    `within`, `may be`, `<`, `>`, `<=`, `>=`, `≤`, `≥` (e.g. "no-op under 0.25 s", "within 4
    ulp", "at most 0.1% of the pixels");
  - a value copied from a configuration file that the same line names (`*.toml`, `*.json`):
    the number appears in that file (e.g. a threshold from tests/golden/thresholds.toml).
`test_scanner_*` check the rule itself on synthetic docs, so the check can fail.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "docs" / "figures"

_NUM = r"(\d+(?:\.\d+)?)"
MEASUREMENT = re.compile(
    r"(?<![\w.])(?P<approx>~\s?|about |around )?" + _NUM
    + r"(?:\s*(?:-|–|to)\s*" + _NUM + r")?"
    + r"(?:(?P<ratio>[x×])(?![\w\s]*?\d)(?!\w)"
    + r"|\s?(?P<unit>ms|µs|us|ns|s|sec|seconds?|min|minutes?|h|hours?|%|MiB|GiB|KiB|MB|GB|KB|fps|ulps?)(?![\w]))")
BOUND = re.compile(r"(?:\bat least|\bat most|\bno more than|\bunder|\bbelow|\bless than|\bmore than|\bwithin|\bmay be"
                   r"|<=|>=|[<>≤≥])\s*$", re.I)
GOAL = re.compile(r"\bgoals?\b", re.I)
CONFIG = re.compile(r"[\w./-]+\.(?:toml|json)\b")
FENCE = re.compile(r"^```.*?^```", re.M | re.S)
INLINE_CODE = re.compile(r"`[^`\n]*`")
LINK = re.compile(r"\]\(\s*<?([^)\s>#]+)")


def _blank(m: re.Match) -> str:
    return re.sub(r"[^\n]", " ", m.group(0))


def _sentence_before(line: str, start: int) -> str:
    head = line[:start]
    cut = max(head.rfind(". "), head.rfind("! "), head.rfind("? "))
    return head[cut + 1:]


def _has_number(text: str, number: str) -> bool:
    return re.search(r"(?<![\d.])" + re.escape(number) + r"(?!\d|\.\d)", text) is not None


def linked_figures(doc: Path, text: str) -> list[Path]:
    out = []
    for target in LINK.findall(text):
        p = (doc.parent / target).resolve()
        if p.parent == FIGURES.resolve() and p.suffix == ".md" and p.is_file():
            out.append(p)
    return sorted(set(out))


def hand_typed(doc: Path, text: str | None = None, figures: list[Path] | None = None) -> list[tuple[int, str, str]]:
    """(line, quoted measurement, why) for every measurement of `doc` that breaks the rule."""
    text = doc.read_text(encoding="utf-8") if text is None else text
    figs = linked_figures(doc, text) if figures is None else figures
    fig_text = "\n".join(f.read_text(encoding="utf-8") for f in figs)
    prose = INLINE_CODE.sub(_blank, FENCE.sub(_blank, text))
    raw_lines = text.splitlines()
    bad = []
    for i, line in enumerate(prose.splitlines(), 1):
        for m in MEASUREMENT.finditer(line):
            before = _sentence_before(line, m.start())
            if BOUND.search(line[:m.start()]) or GOAL.search(before):
                continue
            numbers = [n for n in (m.group(2), m.group(3)) if n]
            configs = [ROOT / c for c in CONFIG.findall(raw_lines[i - 1]) if (ROOT / c).is_file()]
            if configs and all(any(_has_number(c.read_text(encoding="utf-8"), n) for c in configs) for n in numbers):
                continue
            missing = [n for n in numbers if not _has_number(fig_text, n)]
            if missing:
                why = ("the doc links no figure file" if not figs else
                       f"{', '.join(missing)} is in none of {', '.join(f.name for f in figs)}")
                bad.append((i, m.group(0).strip(), why))
    return bad


def doc_files() -> list[Path]:
    docs = [p for p in sorted((ROOT / "docs").rglob("*.md")) if FIGURES not in p.parents]
    return [ROOT / "README.md", *docs]


@pytest.mark.parametrize("doc", doc_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_hand_typed_figures(doc):
    bad = hand_typed(doc)
    assert not bad, (f"{doc.relative_to(ROOT)} quotes measurements that no linked docs/figures/*.md holds "
                     "(write them with a bench script and link the figure, or do not type them):\n"
                     + "\n".join(f"  line {i}: {q!r} ({why})" for i, q, why in bad))


# ----------------------------------------------------------------------------- the scanner
def _scan(tmp_path, doc_text: str, figure_text: str | None = None):
    doc = tmp_path / "doc.md"
    doc.write_text(doc_text)
    figs = []
    if figure_text is not None:
        f = tmp_path / "fig.md"
        f.write_text(figure_text)
        figs = [f]
    return [q for _, q, _ in hand_typed(doc, figures=figs)]


def test_scanner_flags_a_hand_typed_figure(tmp_path):
    assert _scan(tmp_path, "A cold build took 42.7 ms here.\n") == ["42.7 ms"]
    assert _scan(tmp_path, "glslang's tables cost about 80 ms per process.\n", "| x | 79.5 |\n") == ["about 80 ms"]
    assert _scan(tmp_path, "It is 15.1x faster; set-up took 4 to 6 minutes and 1.2 GB.\n") == \
        ["15.1x", "4 to 6 minutes", "1.2 GB"]
    # a range needs both ends in the figure
    assert _scan(tmp_path, "a compile costs 0.7-1.3 ms\n", "| compile | 0.7 | 0.9 | 1.4 |\n") == ["0.7-1.3 ms"]


def test_scanner_accepts_a_figure_from_a_figure_file(tmp_path):
    fig = "| cold | 1.203 | 1.241 | 1.679 |\n| naive / cold | 15.1x |\n"
    assert _scan(tmp_path, "cold 1.241 s median, 15.1x the naive script\n", fig) == []
    # as written: 1.24 is not 1.241
    assert _scan(tmp_path, "cold 1.24 s median\n", fig) == ["1.24 s"]


def test_scanner_exempts_specifications(tmp_path):
    text = "\n".join([
        "Goal: cold 20x faster than naive; no-op under 0.25 s and 5% of cold.",
        "a result within 4 ulp of float64; at most 0.1% of the pixels; at least 5x faster",
        "at 1920 x 1080 and 1280×720, a 4 × 4 matrix, 3x3 blocks, an N x 1 ramp",
        "glslang 12.0.0, naga 30.0.1, widths r8, 16 taps",
        "```", "took 99 ms", "```", "`spirv-val` prints `took 5 ms`",
    ]) + "\n"
    assert _scan(tmp_path, text) == []


def test_scanner_takes_values_of_a_named_config_file(tmp_path, monkeypatch):
    cfg = tmp_path / "limits.toml"
    cfg.write_text("max_percent = 0.35\n")
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    assert _scan(tmp_path, "images may differ in 0.35% of pixels (limits.toml)\n") == []
    assert _scan(tmp_path, "images differed in 0.35% of pixels\n") == ["0.35%"]
    assert _scan(tmp_path, "images differed in 0.36% of pixels (limits.toml)\n") == ["0.36%"]
