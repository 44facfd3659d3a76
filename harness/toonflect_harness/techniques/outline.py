"""outline: screen-space outlines (Diepstraten & Ertl section 3; shaders/outline/).

A post technique: on every view that allows outlines and draws something with
`outline_width > 0` (any technique may declare that param), it adds the G-buffer target
`ids` (rg32uint: object id, width) to the view's shade pass, then the search for outline
pixels (ids -> mask) and `outline_composite` (mask blended over the view's colour). The
search radius R (variants r2 .. r32) is the smallest that covers the widest outline in the
scene (the widest with --no-skip), or the one forced by the `radius` option. Searches:
- `dilate`: the (2R+1)^2 brute-force dilation, the reference (include/outline_dilate.glsl);
- `separable`: exact, two passes of 2R+1 taps (`outline_sep_row`, `outline_sep_column`;
  include/outline_separable.glsl): the same mask pixel for pixel;
- `jfa`: jump flooding (include/outline_jfa.glsl), passes `outline_jfa<i>` of 9 taps with
  steps jfa_steps(R) (a top step, then 2^m .. 1) then JFA_EXTRA, ping-ponging two rg32uint textures of candidates, the last
  writing the mask: cost grows with log R; approximate (rare missed pixels, measured).
The `outline` option picks: "exact" (default): `dilate` below SEPARABLE_FROM, `separable`
from it (chosen by measurement: docs/figures/outline.md); "fast": `jfa`; or a search by name.
"""
from __future__ import annotations

from ..emit import ALPHA_BLEND, pack
from ..graph import Node
from ..technique import PlanError, Post, Target, Technique

RADII = {"r2": 2, "r4": 4, "r8": 8, "r16": 16, "r32": 32}
WIDEST = "r32"
SEARCHES = ("dilate", "separable", "jfa")
SEPARABLE_FROM = 4        # radius from which the separable search is faster than the dilation


JFA_EXTRA = ()            # steps after the shrinking ones (e.g. (1,): "JFA+1"; measured: it does not repair the misses)


def jfa_steps(radius: int) -> list[int]:
    """Jump distances for `radius` (>= 1): the fewest passes whose jumps reach every offset up
    to the radius, then JFA_EXTRA. A pass of 9 taps at step s moves a candidate by -s, 0 or +s
    along each axis; steps that reach [-r, r] and one more step s <= 2r + 1 reach [-(r + s),
    r + s] without a gap. So: binary steps 2^(m-1), ..., 2, 1 (reach r = 2^m - 1) and a top step
    of max(radius - r, r + 1) (at most 2r + 1), with the fewest binary steps that allow it:
    r2 -> 2, 1; r8 -> 5, 2, 1; r32 -> 17, 8, 4, 2, 1 (5 passes where halving from 32 needs 6).
    Base 3 (1, 3, 9, 27: reach 40 in 4 passes) was tried and rejected: on the crowded random
    scenes of tests/test_outline_search.py it misses far more pixels (over the test's bound,
    even with JFA+1), as two kept candidates do not survive jumps that long."""
    m = 0
    while 3 * (2 ** m - 1) + 1 < radius:
        m += 1
    r = 2 ** m - 1
    top = min(max(radius - r, r + 1), 2 * r + 1)
    return [top] + [2 ** i for i in range(m - 1, -1, -1)] + list(JFA_EXTRA)


class Outline(Technique):
    name = "outline"
    summary = "Dilation of the id/width G-buffer into outlines, composited over the view."

    def choose(self, ctx):
        forced = ctx.options.get("radius")
        widths = [p.get("outline_width", 0) for p in ctx.params.values()]
        if forced is not None:
            if forced not in RADII:
                raise PlanError(f"outline radius {forced!r}: not one of {', '.join(RADII)}")
            r = forced
        elif ctx.skip:
            need = max(widths, default=0)
            r = next((n for n, v in sorted(RADII.items(), key=lambda kv: kv[1]) if v >= need), WIDEST)
        else:
            r = WIDEST
        ctx.choices["radius_variant"] = r
        how = ctx.options.get("outline") or "exact"
        if how not in ("exact", "fast", *SEARCHES):
            raise PlanError(f"outline search {how!r}: not one of exact, fast, {', '.join(SEARCHES)}")
        if how == "exact":
            how = "separable" if RADII[r] >= SEPARABLE_FROM else "dilate"
        ctx.choices["outline_search"] = "jfa" if how == "fast" else how

    def post(self, ctx, view, drawn):
        if not view.outlines:
            return None
        if ctx.skip and not any(p.get("outline_width", 0) > 0 for _, _, p in drawn):
            return f"nothing drawn in {view.pass_name('shade')} has an outline"
        variant = f"radius-{ctx.choices['radius_variant']}"
        ids, mask = ctx.sized("ids", view.size), ctx.sized("mask", view.size)
        uses = [[self.name, variant]]

        def dilate(ec, fi):
            st = ec.manifest.stage(self.name, variant, "outline_dilate.frag")
            style = ec.static_buffer("outline.style", "uniform", pack(st, 0, 0, {"color": [*ctx.scene.outline_color, 1.0]}))
            ec.target_texture(mask, "rgba8unorm", view.size)
            pl = ec.pipeline(self.name, variant, "dilate", [{"format": "rgba8unorm"}], False, depth=False)
            return {"name": view.pass_name("outline_dilate"), "color": [{"texture": mask, "clear": [0, 0, 0, 0]}],
                    "depth": None, "draws": [ec.fullscreen(pl, [
                        {"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": style},
                        {"set": 0, "binding": 1, "kind": "texture", "resource": ids}])]}

        def composite(ec, fi):
            pl = ec.pipeline(self.name, variant, "composite", [{"format": "rgba8unorm"}], False,
                             blend=ALPHA_BLEND, depth=False)
            return {"name": view.pass_name("outline_composite"), "color": [{"texture": view.color, "clear": None}],
                    "depth": None, "draws": [ec.fullscreen(pl, [
                        {"set": 0, "binding": 2, "kind": "texture", "resource": mask}])]}

        radius = RADII[ctx.choices["radius_variant"]]

        def search_pass(name: str, program: str, prev: str | None, out: str, step: int = 0):
            def emit(ec, fi):
                st = ec.manifest.stage(self.name, variant, f"outline_{program}.frag")
                style = ec.static_buffer("outline.style", "uniform", pack(st, 0, 0, {"color": [*ctx.scene.outline_color, 1.0]}))
                first = int(prev is None)
                block = ec.static_buffer(f"outline.search.{step}.{first}.{radius}", "uniform",
                                         pack(st, 0, 4, {"search": [step, first, radius, 0]}))
                fmt = "rgba8unorm" if out == mask else "rg32uint"
                ec.target_texture(out, fmt, view.size)
                pl = ec.pipeline(self.name, variant, program, [{"format": fmt}], False, depth=False)
                return {"name": view.pass_name(name), "color": [{"texture": out, "clear": [0, 0, 0, 0]}],
                        "depth": None, "draws": [ec.fullscreen(pl, [
                            {"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": style},
                            {"set": 0, "binding": 1, "kind": "texture", "resource": ids},
                            {"set": 0, "binding": 3, "kind": "texture", "resource": prev or ids},
                            {"set": 0, "binding": 4, "kind": "uniform_buffer", "resource": block}])]}
            return Node(view.pass_name(name), kind=f"outline_{program}", reads=(ids,) + ((prev,) if prev else ()),
                        writes=(out,), emit=emit, info={"view": view.name, "uses": uses, "step": step})

        def search():
            how = ctx.choices["outline_search"]
            if how == "dilate":
                return [Node(view.pass_name("outline_dilate"), kind="outline_dilate", reads=(ids,), writes=(mask,),
                             emit=dilate, info={"view": view.name, "uses": uses})]
            ping = [ctx.sized("outline_rows", view.size), ctx.sized("outline_jump", view.size)]
            if how == "separable":
                return [search_pass("outline_sep_row", "sep_row", None, ping[0]),
                        search_pass("outline_sep_column", "sep_column", ping[0], mask)]
            steps = jfa_steps(radius)
            out, prev = [], None
            for i, step in enumerate(steps):
                last = i == len(steps) - 1
                dst = mask if last else ping[i % 2]
                out.append(search_pass(f"outline_jfa{i}", "jfa_resolve" if last else "jfa_step", prev, dst, step))
                prev = dst
            return out

        def nodes():
            return search() + [Node(view.pass_name("outline_composite"), kind="outline_composite", reads=(mask,),
                                    modifies=(view.color,), emit=composite, info={"view": view.name, "uses": uses})]
        return Post([Target(ids, "rg32uint", [0, 0, 0, 0])], nodes)


TECHNIQUE = Outline()
