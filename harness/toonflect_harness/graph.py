"""The frame graph core: passes declared by their reads and writes, ordered, culled, dumped.

Contract (the design of Frostbite's FrameGraph, O'Donnell GDC 2017; Filament `fg`; Granite)
- Setup: `FrameGraph.add(Node(...))` declares a pass with the transient resources it
  `reads`, `writes` (clears or overwrites) and `modifies` (loads, then writes). A write
  creates a new *version* of the resource; a read binds to the version current at the time
  the pass is declared, so a resource such as a shared depth buffer or G-buffer can be
  written by one view after another and each reader still sees its own view's contents.
- Compile (`compile(outputs)`):
  - orders the passes by their dependencies: read-after-write, write-after-read and
    write-after-write edges, stable in declaration order (Kahn's algorithm);
  - culls every pass none of whose outputs is read by a kept pass or is a frame output
    (dead-pass elimination, walked back from the outputs); each culled pass gets its reason;
  - reports an error for a read of a resource that no earlier pass writes.
- `dump()` is the graph as data for `plan.json`: passes (kept or culled, why), edges.
- A pass's `emit` callable builds its FrameScript pass; the graph never looks inside it.

This module knows no technique and no resource by name: techniques (harness/
toonflect_harness/techniques/) declare passes, the planner (planner.py) drives them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable


class GraphError(RuntimeError):
    """A pass graph that cannot run (a read of something nothing writes, a cycle)."""


@dataclass
class Node:
    name: str
    kind: str = ""                                 # what the pass does (shade, outline_dilate, ...)
    reads: tuple[str, ...] = ()
    writes: tuple[str, ...] = ()
    modifies: tuple[str, ...] = ()
    emit: Callable[..., dict] | None = None        # (emit context, frame index) -> FrameScript pass
    info: dict = field(default_factory=dict)       # shown in the dump (kind, camera, draws, ...)
    # filled by compile()
    inputs: list[tuple[str, int]] = field(default_factory=list)    # (resource, version) read
    outputs: list[tuple[str, int]] = field(default_factory=list)   # (resource, version) produced
    kept: bool = True
    why: str = ""


class FrameGraph:
    def __init__(self) -> None:
        self.nodes: list[Node] = []
        self._version: dict[str, int] = {}
        self._producer: dict[tuple[str, int], Node] = {}
        self._readers: dict[tuple[str, int], list[Node]] = {}
        self.order: list[Node] = []
        self.edges: list[tuple[str, str, str]] = []       # (from pass, to pass, resource@version)
        self.outputs: list[str] = []

    def add(self, node: Node) -> Node:
        if any(n.name == node.name for n in self.nodes):
            raise GraphError(f"two passes named {node.name!r}")
        for r in (*node.reads, *node.modifies):
            v = self._version.get(r)
            if v is None:
                raise GraphError(f"pass {node.name!r} reads {r!r}, which no earlier pass writes")
            node.inputs.append((r, v))
            self._readers.setdefault((r, v), []).append(node)
        for r in (*node.writes, *node.modifies):
            v = self._version.get(r, 0) + 1
            self._version[r] = v
            node.outputs.append((r, v))
            self._producer[(r, v)] = node
        self.nodes.append(node)
        return node

    # ---------------------------------------------------------------------------- compile
    def compile(self, outputs: list[str], cull: bool = True) -> list[Node]:
        """Order and cull; returns the kept passes in execution order."""
        self.outputs = list(outputs)
        index = {id(n): i for i, n in enumerate(self.nodes)}
        deps: dict[int, set[int]] = {id(n): set() for n in self.nodes}
        self.edges = []
        for n in self.nodes:
            for key in n.inputs:                                   # read after write
                p = self._producer[key]
                deps[id(n)].add(id(p))
                self.edges.append((p.name, n.name, f"{key[0]}@{key[1]}"))
            for (r, v) in n.outputs:
                prev = (r, v - 1)
                if prev in self._producer:                         # write after write
                    deps[id(n)].add(id(self._producer[prev]))
                for reader in self._readers.get(prev, []):        # write after read
                    if reader is not n:
                        deps[id(n)].add(id(reader))
        # Kahn's algorithm, ties broken by declaration order
        done: set[int] = set()
        order: list[Node] = []
        while len(order) < len(self.nodes):
            ready = [n for n in self.nodes if id(n) not in done and deps[id(n)] <= done]
            if not ready:
                raise GraphError("the passes form a cycle: " + ", ".join(n.name for n in self.nodes if id(n) not in done))
            nxt = min(ready, key=lambda n: index[id(n)])
            done.add(id(nxt))
            order.append(nxt)
        # dead-pass elimination, from the outputs back
        needed = {(r, self._version[r]) for r in outputs if r in self._version}
        missing = [r for r in outputs if r not in self._version]
        if missing:
            raise GraphError(f"frame output {', '.join(missing)} is written by no pass")
        for n in reversed(order):
            if not cull or any(o in needed for o in n.outputs):
                n.kept = True
                needed.update(n.inputs)
            else:
                n.kept = False
                if not n.why:
                    names = ", ".join(f"{r}" for r, _ in n.outputs) or "nothing"
                    n.why = f"culled: nothing kept reads what it writes ({names})"
        self.order = order
        return [n for n in order if n.kept]

    # ------------------------------------------------------------------------------- dump
    def dump(self) -> dict[str, Any]:
        kept = {n.name for n in self.order if n.kept}
        return {
            "outputs": self.outputs,
            "passes": [{"name": n.name, "kind": n.kind, "kept": n.kept, **({"why": n.why} if not n.kept else {}),
                        "reads": [f"{r}@{v}" for r, v in n.inputs],
                        "writes": [f"{r}@{v}" for r, v in n.outputs], **n.info} for n in self.order],
            "edges": [{"from": a, "to": b, "resource": r, "kept": a in kept and b in kept} for a, b, r in self.edges],
        }
