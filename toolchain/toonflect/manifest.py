"""The reflection manifest: one JSON document describing every output of a build.

Shape (schema: docs/schemas/manifest.schema.json; version in "manifest_version"):
  tools      exact versions of glslang, SPIRV-Tools, naga and toonflect-native
  targets    each target's summary, validators and conventions
  techniques technique -> features, programs, variants -> stage file -> stage entry
  (or, from `toonflect compile`: shaders -> file name -> stage entry)
A stage entry has the entry point, the vertex inputs / stage interface with locations, every
resource with its canonical set/binding, its std140/std430 members (offset, size, type) and
what it becomes in each target, the content hash of the flattened source, and per target the
output file, its SHA-256 and its validators (or why the target cannot express the stage).
A team binds resources from this file alone: docs/manifest.md walks through it.
"""
from __future__ import annotations

import hashlib

from . import precision
from .compiler import StageResult
from .paths import display

MANIFEST_VERSION = 1


def dumps(doc: dict) -> bytes:
    """The manifest as committed: JSON indented by two spaces, keys in insertion order, UTF-8.
    orjson writes exactly what `json.dumps(doc, indent=2, ensure_ascii=False)` would, some
    500 times faster (tests/test_toolchain.py checks the equality)."""
    import orjson
    return orjson.dumps(doc, option=orjson.OPT_INDENT_2) + b"\n"


def document(versions: dict, targets: dict, techniques: dict | None = None, shaders: dict | None = None) -> dict:
    doc = {
        "manifest_version": MANIFEST_VERSION,
        "generator": "toonflect",
        "tools": dict(sorted(versions.items())),
        "targets": {name: {"summary": t.summary, "extension": t.extension,
                           "validated_by": list(t.validated_by), "conventions": t.conventions}
                    for name, t in targets.items()},
    }
    if techniques is not None:
        doc["techniques"] = techniques
    if shaders is not None:
        doc["shaders"] = shaders
    return doc


def technique_entry(tech) -> dict:
    return {
        "summary": tech.summary,
        "reference": tech.reference,
        "recipe": display(tech.recipe_path),
        "programs": {n: {k: v for k, v in p.items()} for n, p in tech.programs.items()},
        "features": {n: {"define": f.define, "stages": list(f.stages), "values": dict(f.values), "doc": f.doc}
                     for n, f in tech.features.items()},
        "variants": {},
    }


def output_bytes(res: StageResult, target: str) -> bytes | None:
    if target == "spirv":
        return res.spirv
    out = res.outputs.get(target)
    if out and out.get("ok"):
        return out["text"].encode()
    return None


def _sampler_units(samplers: list[dict]) -> list[dict]:
    """GLSL ES combined samplers get texture units 0, 1, ... in (texture, sampler) order."""
    ordered = sorted(samplers, key=lambda s: (tuple(s["texture"]), tuple(s.get("sampler") or ()), s["name"]))
    return [dict(s, unit=i) for i, s in enumerate(ordered)]


def _resource_targets(r: dict, res: StageResult, target_names: list[str]) -> dict:
    out = {}
    for t in target_names:
        if t == "spirv":
            out[t] = {"set": r["set"], "binding": r["binding"]}
            continue
        o = res.outputs.get(t)
        if not o or not o.get("ok"):
            continue
        b = o.get("bindings") or {}
        if t == "wgsl":
            out[t] = {"group": r["set"], "binding": r["binding"]}
        elif t == "hlsl":
            out[t] = hlsl_binding(r, b)
        else:
            out[t] = glsl_binding(r, b)
    return out


def hlsl_binding(r: dict, b: dict) -> dict:
    """A resource as the shipped HLSL declares it: textures and buffers at their own register
    and space; a sampler through naga's sampler heap (`SamplerState nagaSamplerHeap[]`, indexed
    by the group's `StructuredBuffer<uint>` index array at `index`), as the stage's
    `bindings.samplers` entry records it, with the heap's register and space added."""
    sb = (r["set"], r["binding"])
    for e in b.get("resources", []):
        if (e.get("set"), e.get("binding")) == sb:
            return {k: v for k, v in e.items() if k not in ("set", "binding")}
    for e in b.get("samplers", []):
        if (e.get("set"), e.get("binding")) == sb:
            heap = b.get("comparison_sampler_heap" if e.get("comparison") else "sampler_heap") or {}
            out = {"name": e["name"], "kind": "sampler", "heap": e["heap"], "index_array": e["index_array"],
                   "index": e["index"]}
            if heap:
                out.update(heap_register=heap.get("register"), heap_space=heap.get("space"))
            return out
    return {}


def glsl_binding(r: dict, b: dict) -> dict:
    sb = [r["set"], r["binding"]]
    if r["kind"] in ("uniform_buffer", "storage_buffer"):
        key = "uniform_blocks" if r["kind"] == "uniform_buffer" else "storage_blocks"
        names = [e["name"] for e in b.get(key, []) if [e["set"], e["binding"]] == sb]
        return {"block": names[0]} if names else {"declared": False}
    units = _sampler_units(b.get("samplers", []))
    if r["kind"] == "texture":
        found = [{"name": s["name"], "texture_unit": s["unit"], "sampler": s.get("sampler")}
                 for s in units if list(s["texture"]) == sb]
    elif r["kind"] == "sampler":
        found = [{"name": s["name"], "texture_unit": s["unit"], "texture": s["texture"]}
                 for s in units if list(s.get("sampler") or []) == sb]
    else:
        return {}
    # naga's GLSL writer drops resources the stage never uses: then there is nothing to bind
    return {"sampler_uniforms": found} if found else {"declared": False}


def _target_entry(res: StageResult, t: str, rel: str) -> dict:
    if t != "spirv" and t not in res.outputs:
        return {"status": "error", "message": res.target_errors.get(t, "no output")}
    if t == "spirv":
        return {"status": "ok", "path": rel, "sha256": hashlib.sha256(res.spirv).hexdigest(),
                "entry_point": res.reflection["entry_point"], "validated_by": ["spirv-val"]}
    o = res.outputs[t]
    if not o.get("ok"):
        return {"status": "unsupported", "reason": o.get("unsupported")}
    e = {"status": "ok", "path": rel, "sha256": hashlib.sha256(o["text"].encode()).hexdigest(),
         "entry_point": o.get("entry_point") or res.reflection["entry_point"],
         "validated_by": list(o.get("validated_by") or [])}
    b = o.get("bindings") or {}
    if t == "hlsl":
        e["bindings"] = {k: v for k, v in b.items() if k != "resources"}
    elif t.startswith("glsl"):
        e["uniform_blocks"] = b.get("uniform_blocks", [])
        e["storage_blocks"] = b.get("storage_blocks", [])
        e["samplers"] = _sampler_units(b.get("samplers", []))
        e["push_constant"] = b.get("push_constant")
        e["mediump"] = precision.manifest_entry(res, t, rel, e)      # docs/targets/glsl-es.md
    return e


def stage_entry(res: StageResult, target_names: list[str], rels: dict[str, str]) -> dict:
    refl = res.reflection
    return {
        "stage": res.unit.stage,
        "source": display(res.unit.source),
        "includes": [display(p) for p in res.flat.files[1:]],
        "defines": dict(sorted(res.unit.defines.items())),
        "source_hash": res.source_hash,
        "entry_point": refl["entry_point"],
        "workgroup_size": refl.get("workgroup_size"),
        "inputs": refl.get("inputs", []),
        "outputs": refl.get("outputs", []),
        "builtins": refl.get("builtins", {}),
        "resources": [dict(r, targets=_resource_targets(r, res, target_names)) for r in refl.get("resources", [])],
        "push_constants": refl.get("push_constants"),
        "targets": {t: _target_entry(res, t, rels[t]) for t in target_names},
    }


def _array_elements(res: StageResult) -> dict[str, dict]:
    """Element variable name -> where SPIR-V has it: the array's set and binding, and the
    element's index (sampler_arrays.rs made one variable per element for naga's targets)."""
    out = {}
    for a in (res.reflection or {}).get("texture_arrays", []):
        for k, e in enumerate(a["elements"]):
            out[e["name"]] = {"set": a["set"], "binding": a["binding"], "array": a["name"], "array_element": k}
    return out


def texture_array_entries(res: StageResult, resources: list[dict]) -> list[dict]:
    """Each array of textures or samplers of the source: SPIR-V keeps the array (one binding,
    descriptorCount = size); naga's targets get one resource per element, element 0 at the
    array's binding and element k at `elements[k].binding`. `resources` (the stage entry's,
    one per element) get `array` / `array_element` and their SPIR-V side corrected."""
    elems = _array_elements(res)
    for r in resources:
        e = elems.get(r.get("name"))
        if e is None:
            e = elems.get(r.get("split_from"))
            if e is None:
                continue
        r["array"], r["array_element"] = e["array"], e["array_element"]
        if "spirv" in r.get("targets", {}):
            spirv = {"set": e["set"], "binding": e["binding"], "array_element": e["array_element"]}
            if "combined_image_sampler" in r["targets"]["spirv"]:
                spirv["combined_image_sampler"] = e["array"]
            r["targets"]["spirv"] = spirv
    return [dict(a) for a in (res.reflection or {}).get("texture_arrays", [])]


def combined_sampler_entries(res: StageResult, target_names: list[str], resources: list[dict]) -> list[dict]:
    """What each target binds for each combined image sampler of the source: SPIR-V keeps
    the combined sampler at its set/binding; naga's targets see a texture at that binding
    and a sampler at `sampler_binding` (the split, spirv_pass.rs), and GLSL ES combines them
    again into one sampler uniform. `resources` (the stage entry's) get the SPIR-V side
    corrected: the split sampler does not exist there."""
    out = []
    for s in (res.reflection or {}).get("combined_samplers", []):
        tex = next((r for r in resources if (r["set"], r["binding"]) == (s["set"], s["binding"])), None)
        smp = next((r for r in resources if (r["set"], r["binding"]) == (s["set"], s["sampler_binding"])), None)
        spirv = {"set": s["set"], "binding": s["binding"], "combined_image_sampler": s["name"]}
        elem = _array_elements(res).get(s["name"])
        if elem is not None:          # element k of an array: SPIR-V binds the array's element k
            spirv = {"set": elem["set"], "binding": elem["binding"], "array_element": elem["array_element"],
                     "combined_image_sampler": elem["array"]}
        for r in (tex, smp):
            if r is not None:
                r["split_from"] = s["name"]
                if "spirv" in r.get("targets", {}):
                    r["targets"]["spirv"] = dict(spirv)
        targets = {}
        for t in target_names:
            if t == "spirv":
                targets[t] = dict(spirv, kind="combined_image_sampler")
            elif tex is None or t not in tex.get("targets", {}):
                continue
            elif t in ("wgsl", "hlsl"):
                targets[t] = {"texture": tex["targets"][t], "sampler": (smp or {}).get("targets", {}).get(t)}
            else:
                targets[t] = tex["targets"][t]
        e = {"name": s["name"], "set": s["set"], "binding": s["binding"],
             "sampler_binding": s["sampler_binding"], "targets": targets}
        if elem is not None:
            e.update(array=elem["array"], array_element=elem["array_element"])
        out.append(e)
    return out


def spec_constant_entries(res: StageResult, target_names: list[str]) -> list[dict]:
    """Each specialization constant: SPIR-V keeps it (VkSpecializationInfo works); WGSL
    keeps it as an `override` with the same id where naga could, else its default is
    folded in; HLSL and GLSL ES always get the default value folded in."""
    out = []
    for c in (res.reflection or {}).get("spec_constants", []):
        per = {}
        for t in target_names:
            if t == "spirv":
                per[t] = {"specializable": True, "constant_id": c["id"]}
            elif t == "wgsl" and c.get("wgsl") == "override":
                per[t] = {"override": True, "id": c["id"]}
            else:
                per[t] = {"folded": c["default"]}
        out.append({"id": c["id"], "name": c.get("name"), "type": c["type"], "default": c["default"], "targets": per})
    return out
