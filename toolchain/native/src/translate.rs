//! naga: SPIR-V in, WGSL / HLSL / GLSL ES out (each validated), and WGSL -> SPIR-V.

use std::collections::{BTreeMap, BTreeSet};

use naga::back::{glsl, hlsl, spv as spv_out, wgsl};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::{AddressSpace, ImageClass, Module, ResourceBinding, StorageAccess, TypeInner};
use regex::Regex;
use serde_json::{json, Value};

use crate::ffi::{self, Stage};
use crate::hlsl_fix;
use crate::panics::guard;
use crate::spirv_info::{self, SpirvInfo};

thread_local! {
    /// Milliseconds spent validating the current target's output (the validator's part of a
    /// target's time; `naga_translate` reports it as `<target>_validate` when asked to time).
    static VALIDATE_MS: std::cell::Cell<f64> = std::cell::Cell::new(0.0);
}

/// Run `f`, adding its time to the current target's validation time.
fn validating<T>(f: impl FnOnce() -> T) -> T {
    let t0 = std::time::Instant::now();
    let r = f();
    VALIDATE_MS.with(|v| v.set(v.get() + t0.elapsed().as_secs_f64() * 1e3));
    r
}

/// The validation time gathered since the last call (and reset it).
pub fn take_validate_ms() -> f64 {
    VALIDATE_MS.with(|v| v.replace(0.0))
}

pub fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(c) = src {
        let t = c.to_string();
        if !s.contains(&t) {
            s.push_str(": ");
            s.push_str(&t);
        }
        src = c.source();
    }
    s
}

pub struct Parsed {
    pub module: Module,
    pub info: ModuleInfo,
    pub ep_index: usize,
    pub spv: SpirvInfo,
    /// The module with every override replaced by its default value (naga's
    /// `process_overrides`), for the writers that have no overrides (HLSL, GLSL ES).
    pub baked: Option<Box<Parsed>>,
    /// Combined image samplers split for naga (spirv_pass::split_combined).
    pub splits: Vec<crate::spirv_pass::Split>,
    /// Arrays of textures or samplers made into one variable per element (sampler_arrays.rs).
    pub arrays: Vec<crate::sampler_arrays::ArrayInfo>,
    /// Specialization constants (SpecId, name, type, default) and what naga made of them:
    /// "override" (kept: WGSL `override`) or "folded" (the default value, in every target).
    pub spec_constants: Vec<Value>,
    pub spec_folded: bool,
    /// Gap fills applied to naga's input (spirv_fill.rs): "subpass_input", "struct_varyings".
    pub gap_fills: Vec<&'static str>,
}

/// A failure to read valid SPIR-V: `unsupported` when naga 30 cannot express a construct
/// glslang produced (spirv-val accepted the module), with the reason.
pub struct ParseFailure {
    pub message: String,
    pub unsupported: bool,
}

impl From<String> for ParseFailure {
    fn from(message: String) -> Self {
        ParseFailure { message, unsupported: false }
    }
}

pub fn validate_module(module: &Module, caps: Capabilities) -> Result<ModuleInfo, String> {
    Validator::new(ValidationFlags::all(), caps)
        .validate(module)
        .map_err(|e| format!("naga validation: {}", error_chain(e.as_inner())))
}

fn find_entry(module: &Module, stage: Option<Stage>) -> Result<usize, String> {
    let idx = match stage {
        Some(st) => module.entry_points.iter().position(|ep| ep.stage == st.naga()),
        None => {
            if module.entry_points.is_empty() {
                None
            } else {
                Some(0)
            }
        }
    };
    idx.ok_or_else(|| {
        format!(
            "no {} entry point in the module (has: {})",
            stage.map(|s| s.as_str()).unwrap_or("any"),
            module.entry_points.iter().map(|e| format!("{} {:?}", e.name, e.stage)).collect::<Vec<_>>().join(", ")
        )
    })
}

fn naga_parse(words: &[u32], stage: Option<Stage>, original: &[u32]) -> Result<Parsed, String> {
    let bytes = spirv_info::bytes_from_words(words);
    let options = naga::front::spv::Options {
        adjust_coordinate_space: true,
        strict_capabilities: false,
        block_ctx_dump_prefix: None,
    };
    let module = naga::front::spv::parse_u8_slice(&bytes, &options)
        .map_err(|e| format!("naga spv-in: {}", error_chain(&e)))?;
    let info = validate_module(&module, Capabilities::all())?;
    let ep_index = find_entry(&module, stage)?;
    Ok(Parsed {
        module,
        info,
        ep_index,
        spv: spirv_info::scan(original),
        baked: None,
        splits: vec![],
        arrays: vec![],
        spec_constants: vec![],
        spec_folded: false,
        gap_fills: vec![],
    })
}

/// SPIR-V (glslang's, valid) -> naga module, through the passes naga's reader needs:
/// readonly buffers, combined image samplers split, specialization constants kept as
/// overrides where naga can read them, else folded to their defaults.
pub const DEFAULT_SAMPLER_OFFSET: u32 = 100;

pub fn parse_spirv_with(words: &[u32], stage: Option<Stage>, sampler_offset: u32) -> Result<Parsed, ParseFailure> {
    use crate::spirv_pass;
    let unsupported = |m: String| ParseFailure { message: m, unsupported: true };
    let mut input = spirv_info::propagate_nonwritable(words).unwrap_or_else(|| words.to_vec());
    let mut gap_fills = vec![];
    if let Some(w) = crate::spirv_fill::subpass_to_fetch(&input).map_err(|e| unsupported(format!("subpass input: {e}")))? {
        input = w;
        gap_fills.push("subpass_input");
    }
    if let Some(w) = crate::spirv_fill::flatten_io_structs(&input).map_err(|e| unsupported(format!("struct varyings: {e}")))? {
        input = w;
        gap_fills.push("struct_varyings");
    }
    crate::spirv_fill::check_arrayed_size_queries(&input).map_err(unsupported)?;
    if let Some(w) = crate::spirv_fill::declare_coordinate_types(&input)? {
        input = w;
    }
    if let Some(w) = crate::spirv_fill::exact_smod(&input)? {
        input = w;
        gap_fills.push("signed_modulo");
    }
    let mut arrays = vec![];
    if let Some((w, a)) = crate::sampler_arrays::scalarize(&input).map_err(|e| unsupported(format!("arrays of textures: {e}")))? {
        input = w;
        arrays = a;
        gap_fills.push("texture_arrays");
    }
    let mut splits = vec![];
    if let Some((w, s)) = spirv_pass::split_combined(&input, sampler_offset)
        .map_err(|e| unsupported(format!("combined image sampler: {e}")))?
    {
        input = w;
        splits = s;
    }
    if let Some(path) = std::env::var_os("TOONFLECT_NATIVE_DUMP_NAGA_INPUT") {
        // checking the passes: the words naga reads (spirv-val / spirv-dis them); into a
        // folder, one file per module named by an FNV-1a hash of glslang's words
        let mut path = std::path::PathBuf::from(path);
        if path.is_dir() {
            let h = words.iter().fold(0xcbf29ce484222325u64, |h, w| (h ^ *w as u64).wrapping_mul(0x100000001b3));
            path.push(format!("{h:016x}.spv"));
        }
        let _ = std::fs::write(path, spirv_info::bytes_from_words(&input));
    }
    let (spec_constants, keepable) = spirv_pass::spec_constants(&input).map_err(ParseFailure::from)?;
    let fold = |w: &[u32]| -> Result<Vec<u32>, ParseFailure> {
        spirv_pass::fold_spec_constants(w)
            .map_err(|e| unsupported(format!("specialization constants: {e}")))
            .map(|o| o.unwrap_or_else(|| w.to_vec()))
    };
    let classify = |e: String| {
        // glslang's SPIR-V passed spirv-val: whatever naga's reader or validator refuses
        // is a construct naga 30 cannot express
        unsupported(format!("naga 30 cannot read this SPIR-V: {e}"))
    };
    let (mut parsed, folded) = if spec_constants.is_empty() {
        (naga_parse(&input, stage, words).map_err(classify)?, false)
    } else if keepable {
        match naga_parse(&input, stage, words) {
            Ok(p) => (p, false),
            Err(e) => {
                if std::env::var_os("TOONFLECT_NATIVE_DEBUG").is_some() {
                    eprintln!("overrides refused by naga, folding: {e}");
                }
                (naga_parse(&fold(&input)?, stage, words).map_err(classify)?, true)
            }
        }
    } else {
        (naga_parse(&fold(&input)?, stage, words).map_err(classify)?, true)
    };
    if !parsed.module.overrides.is_empty() {
        let ep = &parsed.module.entry_points[parsed.ep_index];
        let (m, i) = naga::back::pipeline_constants::process_overrides(
            &parsed.module,
            &parsed.info,
            Some((ep.stage, &ep.name)),
            &Default::default(),
        )
        .map_err(|e| unsupported(format!("specialization constants: naga could not fold them: {}", error_chain(&e))))?;
        let (m, i) = (m.into_owned(), i.into_owned());
        let ep_index = find_entry(&m, stage).map_err(ParseFailure::from)?;
        parsed.baked = Some(Box::new(Parsed {
            module: m,
            info: i,
            ep_index,
            spv: spirv_info::scan(words),
            baked: None,
            splits: vec![],
            arrays: vec![],
            spec_constants: vec![],
            spec_folded: true,
            gap_fills: vec![],
        }));
    }
    parsed.spec_constants = spec_constants
        .into_iter()
        .map(|mut v| {
            v["wgsl"] = json!(if folded { "folded" } else { "override" });
            v
        })
        .collect();
    parsed.spec_folded = folded;
    parsed.splits = splits;
    parsed.arrays = arrays;
    parsed.gap_fills = gap_fills;
    Ok(parsed)
}

/// One target's result object.
fn target_result(
    ok: bool,
    unsupported: Option<String>,
    text: String,
    log: String,
    validated_by: &[&str],
    bindings: Value,
) -> Value {
    json!({
        "ok": ok,
        "unsupported": unsupported,
        "text": text,
        "log": log,
        "validated_by": validated_by,
        "bindings": bindings,
    })
}

fn failure(log: String) -> Value {
    target_result(false, None, String::new(), log, &[], Value::Null)
}

fn kind_of(module: &Module, var: &naga::GlobalVariable) -> &'static str {
    crate::reflect::resource_kind(module, var.space, var.ty)
}

fn sorted_resources(module: &Module) -> Vec<(ResourceBinding, naga::Handle<naga::GlobalVariable>)> {
    let mut v: Vec<_> = module
        .global_variables
        .iter()
        .filter_map(|(h, var)| var.binding.map(|b| (b, h)))
        .collect();
    v.sort_by_key(|(b, _)| (b.group, b.binding));
    v
}

// ---------------------------------------------------------------------------------------
// WGSL

fn wgsl_bindings(module: &Module) -> Value {
    let list: Vec<Value> = sorted_resources(module)
        .into_iter()
        .map(|(b, h)| {
            let var = &module.global_variables[h];
            json!({"group": b.group, "binding": b.binding, "name": var.name, "kind": kind_of(module, var)})
        })
        .collect();
    json!({ "resources": list })
}

pub fn to_wgsl(p: &Parsed) -> Value {
    for (_, var) in p.module.global_variables.iter() {
        if let TypeInner::BindingArray { .. } = p.module.types[var.ty].inner {
            let reason = format!(
                "wgsl: arrays of textures or samplers ('{}') need wgpu's native binding_array extension, which WebGPU does not have",
                var.name.clone().unwrap_or_default()
            );
            return target_result(false, Some(reason.clone()), String::new(), reason, &[], Value::Null);
        }
    }
    let text = match wgsl::write_string(&p.module, &p.info, wgsl::WriterFlags::empty()) {
        Ok(t) => t,
        Err(e) => {
            let msg = format!("naga wgsl-out: {}", error_chain(&e));
            return match e {
                wgsl::Error::Unsupported { .. } | wgsl::Error::UnsupportedRelationalFunction(_) => {
                    target_result(false, Some(msg.clone()), String::new(), msg, &[], Value::Null)
                }
                _ => failure(msg),
            };
        }
    };
    let mut log = String::new();
    let ok = validating(|| match naga::front::wgsl::parse_str(&text) {
        Err(e) => {
            log.push_str(&format!("WGSL re-parse failed:\n{}", e.emit_to_string(&text)));
            false
        }
        Ok(m) => match Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&m) {
            Ok(_) => true,
            Err(e) => {
                // Retry with every naga capability: the text is valid naga WGSL but needs
                // features beyond WebGPU's defaults (push constants, ...).
                match Validator::new(ValidationFlags::all(), Capabilities::all()).validate(&m) {
                    Ok(_) => {
                        log.push_str(&format!(
                            "warning: WGSL needs capabilities beyond WebGPU's defaults: {}\n",
                            e.emit_to_string(&text).trim_end()
                        ));
                        true
                    }
                    Err(e2) => {
                        log.push_str(&format!("WGSL validation failed:\n{}", e2.emit_to_string(&text)));
                        false
                    }
                }
            }
        },
    });
    target_result(ok, None, text, log, if ok { &["naga"] } else { &[] }, wgsl_bindings(&p.module))
}

// ---------------------------------------------------------------------------------------
// HLSL

fn bind_target(space: u8, register: u32) -> hlsl::BindTarget {
    hlsl::BindTarget {
        space,
        register,
        binding_array_size: None,
        dynamic_storage_buffer_offsets_index: None,
        restrict_indexing: false,
    }
}

fn hlsl_register_class(module: &Module, var: &naga::GlobalVariable) -> &'static str {
    match var.space {
        AddressSpace::Uniform => "b",
        AddressSpace::Storage { access } => {
            if access.contains(StorageAccess::STORE) {
                "u"
            } else {
                "t"
            }
        }
        _ => match kind_of(module, var) {
            "storage_texture" => "u",
            "sampler" => "s",
            _ => "t",
        },
    }
}

/// (set, binding) -> glslang format name of every storage texture in the module.
pub fn storage_formats(module: &Module) -> BTreeMap<(u32, u32), String> {
    let mut m = BTreeMap::new();
    for (_, var) in module.global_variables.iter() {
        let Some(rb) = var.binding else { continue };
        let inner = match module.types[var.ty].inner {
            TypeInner::BindingArray { base, .. } => &module.types[base].inner,
            ref o => o,
        };
        if let TypeInner::Image { class: ImageClass::Storage { format, .. }, .. } = *inner {
            if let Some(f) = hlsl_fix::glslang_format(format) {
                m.insert((rb.group, rb.binding), f.to_string());
            }
        }
    }
    m
}

pub fn hlsl_options(module: &Module) -> Result<hlsl::Options, String> {
    let mut options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V6_0,
        fake_missing_bindings: false,
        immediates_target: Some(bind_target(hlsl_fix::IMMEDIATES_SPACE, hlsl_fix::IMMEDIATES_REGISTER)),
        sampler_heap_target: hlsl::SamplerHeapBindTargets {
            standard_samplers: bind_target(hlsl_fix::SAMPLER_HEAP_SPACE, hlsl_fix::SAMPLER_HEAP_REGISTER),
            comparison_samplers: bind_target(
                hlsl_fix::COMPARISON_SAMPLER_HEAP_SPACE,
                hlsl_fix::COMPARISON_SAMPLER_HEAP_REGISTER,
            ),
        },
        ..Default::default()
    };
    for (rb, h) in sorted_resources(module) {
        if rb.group >= 128 {
            return Err(format!("descriptor set {} does not fit an HLSL space below 128", rb.group));
        }
        let mut t = bind_target(rb.group as u8, rb.binding);
        if let TypeInner::BindingArray { size: naga::ArraySize::Constant(n), .. } = module.types[module.global_variables[h].ty].inner {
            t.binding_array_size = Some(n.get());
        }
        options.binding_map.insert(rb, t);
        if kind_of(module, &module.global_variables[h]) == "sampler" {
            options.sampler_buffer_binding_map.insert(
                hlsl::SamplerIndexBufferKey { group: rb.group },
                bind_target(hlsl_fix::SAMPLER_INDEX_ARRAY_SPACE, rb.group),
            );
        }
    }
    Ok(options)
}

fn hlsl_bindings(module: &Module, text: &str, entry: &str) -> Value {
    static INDEX_RE: std::sync::OnceLock<Regex> = std::sync::OnceLock::new();
    let index_re = INDEX_RE.get_or_init(|| {
        Regex::new(r"(?m)^StructuredBuffer<uint>\s+(\w+)\s*:\s*register\(t(\d+),\s*space(\d+)\);").unwrap()
    });
    let mut index_arrays: BTreeMap<u32, String> = BTreeMap::new(); // group -> name
    for c in index_re.captures_iter(text) {
        if c[3].parse::<u8>().ok() == Some(hlsl_fix::SAMPLER_INDEX_ARRAY_SPACE) {
            index_arrays.insert(c[2].parse().unwrap_or(0), c[1].to_string());
        }
    }
    let mut resources = Vec::new();
    let mut samplers = Vec::new();
    let mut slots: BTreeMap<u32, u32> = BTreeMap::new(); // group -> max binding + 1
    for (rb, h) in sorted_resources(module) {
        let var = &module.global_variables[h];
        let kind = kind_of(module, var);
        if kind == "sampler" {
            let comparison = matches!(module.types[var.ty].inner, TypeInner::Sampler { comparison: true });
            let e = slots.entry(rb.group).or_insert(0);
            *e = (*e).max(rb.binding + 1);
            samplers.push(json!({
                "set": rb.group, "binding": rb.binding, "name": var.name,
                "comparison": comparison,
                "heap": if comparison { "nagaComparisonSamplerHeap" } else { "nagaSamplerHeap" },
                "index_array": index_arrays.get(&rb.group),
                "index": rb.binding,
            }));
        } else {
            resources.push(json!({
                "set": rb.group, "binding": rb.binding, "name": var.name, "kind": kind,
                "register": format!("{}{}", hlsl_register_class(module, var), rb.binding),
                "space": rb.group,
            }));
        }
    }
    let has_heaps = text.contains("nagaSamplerHeap[");
    let heap = |name: &str, reg: u32, space: u8| {
        json!({"name": name, "register": format!("s{reg}"), "space": space, "size": hlsl_fix::SAMPLER_HEAP_SIZE})
    };
    let arrays: Vec<Value> = index_arrays
        .iter()
        .map(|(g, n)| {
            json!({"group": g, "name": n, "register": format!("t{g}"), "space": hlsl_fix::SAMPLER_INDEX_ARRAY_SPACE,
                   "min_length": slots.get(g).copied().unwrap_or(0)})
        })
        .collect();
    let mut push = Value::Null;
    for (_, var) in module.global_variables.iter() {
        if var.space == AddressSpace::Immediate {
            let mut layouter = naga::proc::Layouter::default();
            let size = layouter.update(module.to_ctx()).ok().map(|_| layouter[var.ty].size);
            push = json!({
                "name": var.name,
                "register": format!("b{}", hlsl_fix::IMMEDIATES_REGISTER),
                "space": hlsl_fix::IMMEDIATES_SPACE,
                "size": size,
                "num_32bit_values": size.map(|s| s.div_ceil(4)),
            });
        }
    }
    json!({
        "entry_point": entry,
        "shader_model": "6_0",
        "resources": resources,
        "sampler_heap": if has_heaps { heap("nagaSamplerHeap", hlsl_fix::SAMPLER_HEAP_REGISTER, hlsl_fix::SAMPLER_HEAP_SPACE) } else { Value::Null },
        "comparison_sampler_heap": if has_heaps { heap("nagaComparisonSamplerHeap", hlsl_fix::COMPARISON_SAMPLER_HEAP_REGISTER, hlsl_fix::COMPARISON_SAMPLER_HEAP_SPACE) } else { Value::Null },
        "sampler_index_arrays": arrays,
        "samplers": samplers,
        "push_constants": push,
    })
}

pub struct HlslCompiled {
    pub rewritten: String,
    pub ok: bool,
    pub words: Vec<u32>,
    pub log: String,
    pub rewrites: Vec<String>,
}

/// The glslang round trip of naga HLSL (validation, and `hlsl_to_spirv`).
pub fn hlsl_compile(
    text: &str,
    stage: Stage,
    entry: &str,
    invert_y: bool,
    formats: &BTreeMap<(u32, u32), String>,
    name: &str,
) -> HlslCompiled {
    let rw = match hlsl_fix::rewrite(text, entry, formats) {
        Ok(r) => r,
        Err(e) => {
            return HlslCompiled { rewritten: String::new(), ok: false, words: vec![], log: format!("ERROR: {e}\n"), rewrites: vec![] }
        }
    };
    let mut flags = ffi::HLSL | ffi::SPIRV;
    if invert_y {
        flags |= ffi::INVERT_Y;
    }
    if rw.no_storage_format {
        flags |= ffi::NO_STORAGE_FORMAT;
    }
    let c = ffi::compile(stage, &rw.text, name, entry, flags);
    let mut log = c.log;
    let mut ok = c.ok;
    if ok {
        let (vok, vlog) = ffi::spirv_validate(&c.words, 0);
        if !vok {
            ok = false;
            log.push_str("spirv-val (vulkan1.1) of glslang's SPIR-V failed:\n");
            log.push_str(&vlog);
        }
    }
    HlslCompiled { rewritten: rw.text, ok, words: c.words, log, rewrites: rw.rewrites }
}

pub fn to_hlsl(p: &Parsed, stage: Stage) -> Value {
    if let Some(f) = hlsl_writer_gap(&p.module) {
        let reason = format!("hlsl: naga 30's HLSL writer has no {f}() (write_expr_math {f})");
        let mut r = target_result(false, Some(reason.clone()), String::new(), reason, &[], Value::Null);
        r["writer_gap"] = json!(f);
        return r;
    }
    let options = match hlsl_options(&p.module) {
        Ok(o) => o,
        Err(e) => return target_result(false, Some(e.clone()), String::new(), e, &[], Value::Null),
    };
    let ep = &p.module.entry_points[p.ep_index];
    let pipeline_options = hlsl::PipelineOptions { entry_point: Some((ep.stage, ep.name.clone())) };
    let mut text = String::new();
    let refl = {
        let mut w = hlsl::Writer::new(&mut text, &options, &pipeline_options);
        match w.write(&p.module, &p.info, None) {
            Ok(r) => r,
            Err(e) => {
                let msg = format!("naga hlsl-out: {}", error_chain(&e));
                let unsupported = match &e {
                    hlsl::Error::UnsupportedScalar(_) | hlsl::Error::ShaderModelTooLow(..) => true,
                    hlsl::Error::Custom(m) | hlsl::Error::Unimplemented(m) => m.starts_with("Unsupported"),
                    _ => false,
                };
                return if unsupported {
                    target_result(false, Some(msg.clone()), String::new(), msg, &[], Value::Null)
                } else {
                    failure(msg)
                };
            }
        }
    };
    let entry = match refl.entry_point_names.first() {
        Some(Ok(n)) => n.clone(),
        Some(Err(e)) => return failure(format!("naga hlsl-out: {e}")),
        None => return failure("naga hlsl-out wrote no entry point".into()),
    };
    let formats = storage_formats(&p.module);
    let c = validating(|| hlsl_compile(&text, stage, &entry, true, &formats, "naga.hlsl"));
    if !c.ok && c.log.contains("sampler binding arrays") {
        let reason = "hlsl: arrays of samplers: naga 30 indexes its sampler heap through a buffer, which the glslang HLSL validator cannot compile (not validated, not shipped)".to_string();
        return target_result(false, Some(reason.clone()), String::new(), reason, &[], Value::Null);
    }
    let mut bindings = hlsl_bindings(&p.module, &text, &entry);
    let storage: Vec<Value> = formats
        .iter()
        .map(|((s, b), f)| json!({"set": s, "binding": b, "format": f}))
        .collect();
    bindings["storage_texture_formats"] = json!(storage);
    let mut out = target_result(c.ok, None, text, c.log, if c.ok { &["glslang-hlsl"] } else { &[] }, bindings);
    out["entry_point"] = json!(entry);
    out["glslang_rewrites"] = json!(c.rewrites);
    out
}

// ---------------------------------------------------------------------------------------
// GLSL ES

fn glsl_unsupported(e: &glsl::Error) -> bool {
    matches!(
        e,
        glsl::Error::MissingFeatures(_)
            | glsl::Error::VersionNotSupported
            | glsl::Error::ImageMultipleSamplers
            | glsl::Error::UnsupportedExternal(_)
            | glsl::Error::UnsupportedScalar(_)
            | glsl::Error::MultipleImmediateData
            | glsl::Error::FirstSamplingNotSupported
    )
}

fn glsl_uniform_type(t: &glsl::GlslUniformType) -> String {
    let scalar = |s: &glsl::GlslScalar| match s.kind {
        glsl::GlslScalarKind::Float => format!("f{}", s.width as u32 * 8),
        glsl::GlslScalarKind::Sint => format!("i{}", s.width as u32 * 8),
        glsl::GlslScalarKind::Uint => format!("u{}", s.width as u32 * 8),
    };
    match t {
        glsl::GlslUniformType::Scalar(s) => scalar(s),
        glsl::GlslUniformType::Vector { size, scalar: s } => format!("vec{}<{}>", *size as u32, scalar(s)),
        glsl::GlslUniformType::Matrix { columns, rows, scalar: s } => {
            format!("mat{}x{}<{}>", *columns as u32, *rows as u32, scalar(s))
        }
    }
}

fn rb_pair(module: &Module, h: naga::Handle<naga::GlobalVariable>) -> Value {
    match module.global_variables[h].binding {
        Some(b) => json!([b.group, b.binding]),
        None => Value::Null,
    }
}

/// What GLSL ES (or naga's GLSL writer) cannot express in this module, named.
fn glsl_es_limit(m: &Module, version: u16, stage: Stage) -> Option<String> {
    if version < 310 && stage == Stage::Comp {
        return Some("glsl300es: GLSL ES 3.00 has no compute shaders".into());
    }
    for (_, var) in m.global_variables.iter() {
        let name = var.name.clone().unwrap_or_default();
        match m.types[var.ty].inner {
            TypeInner::BindingArray { .. } => {
                return Some(format!(
                    "glsl{version}es: arrays of textures or samplers ('{name}') are not supported by naga 30's GLSL writer"
                ))
            }
            TypeInner::Image { class: ImageClass::Sampled { multi: true, .. } | ImageClass::Depth { multi: true }, .. } if version < 310 => {
                return Some(format!("glsl300es: multisampled texture '{name}': GLSL ES 3.00 has no sampler2DMS (ES 3.10 has)"))
            }
            TypeInner::Image { class: ImageClass::Storage { format, .. }, .. }
                if !matches!(format, naga::StorageFormat::Rgba32Float | naga::StorageFormat::Rgba16Float | naga::StorageFormat::R32Float
                    | naga::StorageFormat::Rgba8Unorm | naga::StorageFormat::Rgba8Snorm | naga::StorageFormat::Rgba32Sint
                    | naga::StorageFormat::Rgba16Sint | naga::StorageFormat::Rgba8Sint | naga::StorageFormat::R32Sint
                    | naga::StorageFormat::Rgba32Uint | naga::StorageFormat::Rgba16Uint | naga::StorageFormat::Rgba8Uint
                    | naga::StorageFormat::R32Uint) =>
            {
                return Some(format!(
                    "glsl{version}es: storage image '{name}' has format {format:?}, which GLSL ES 3.10 images cannot have (naga would need GL_NV_image_formats)"
                ))
            }
            TypeInner::Image { class: ImageClass::Storage { format, access }, .. }
                if access.contains(StorageAccess::LOAD | StorageAccess::STORE)
                    && !matches!(format, naga::StorageFormat::R32Float | naga::StorageFormat::R32Sint | naga::StorageFormat::R32Uint) =>
            {
                return Some(format!(
                    "glsl{version}es: read-write image '{name}' has format {format:?}; GLSL ES allows read-write images only in r32f, r32i and r32ui"
                ))
            }
            _ => {}
        }
    }
    None
}

/// Math functions naga 30's HLSL writer leaves unimplemented, used by this module.
fn hlsl_writer_gap(m: &Module) -> Option<&'static str> {
    let uses = |f: &naga::Function| {
        f.expressions.iter().any(|(_, e)| matches!(e, naga::Expression::Math { fun: naga::MathFunction::Inverse, .. }))
    };
    if m.functions.iter().any(|(_, f)| uses(f)) || m.entry_points.iter().any(|ep| uses(&ep.function)) {
        return Some("inverse");
    }
    None
}

pub fn to_glsl_es(p: &Parsed, stage: Stage, version: u16) -> Value {
    let ep = &p.module.entry_points[p.ep_index];
    if let Some(reason) = glsl_es_limit(&p.module, version, stage) {
        return target_result(false, Some(reason.clone()), String::new(), reason, &[], Value::Null);
    }
    // GLES 3.1 has no API to re-bind shader storage blocks or image uniforms (no
    // glShaderStorageBlockBinding; image units come from the shader), so for 3.10 those get
    // `layout(binding = N)`: N numbers the module's storage buffers, and separately its
    // storage images, in (set, binding) order. Uniform blocks and samplers stay unbound
    // (bound by name with glUniformBlockBinding / glUniform1i), as in 3.00.
    let mut binding_map = glsl::BindingMap::default();
    let mut gl_bindings: BTreeMap<(u32, u32), u8> = BTreeMap::new();
    if version >= 310 {
        let (mut ssbo, mut image) = (0u32, 0u32);
        for (rb, h) in sorted_resources(&p.module) {
            let var = &p.module.global_variables[h];
            let counter = match kind_of(&p.module, var) {
                "storage_buffer" => &mut ssbo,
                "storage_texture" => &mut image,
                _ => continue,
            };
            let Ok(n) = u8::try_from(*counter) else { continue };
            binding_map.insert(rb, n);
            gl_bindings.insert((rb.group, rb.binding), n);
            *counter += 1;
        }
    }
    let options = glsl::Options {
        version: glsl::Version::Embedded { version, is_webgl: false },
        writer_flags: glsl::WriterFlags::ADJUST_COORDINATE_SPACE,
        binding_map,
        zero_initialize_workgroup_memory: true,
    };
    let pipeline_options = glsl::PipelineOptions {
        shader_stage: ep.stage,
        entry_point: ep.name.clone(),
        multiview: None,
    };
    let mut text = String::new();
    let result = glsl::Writer::new(
        &mut text,
        &p.module,
        &p.info,
        &options,
        &pipeline_options,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write());
    let refl = match result {
        Ok(r) => r,
        Err(e) => {
            let msg = format!("naga glsl-out (ES {version}): {}", error_chain(&e));
            if glsl_unsupported(&e) {
                let reason = match (&e, stage) {
                    (glsl::Error::MissingFeatures(_), Stage::Comp) if version < 310 => {
                        format!("GLSL ES {version} has no compute shaders ({msg})")
                    }
                    (glsl::Error::MissingFeatures(f), _) if version < 310 && f.contains(glsl::Features::BUFFER_STORAGE) => {
                        format!("glsl300es: GLSL ES 3.00 has no storage buffers ({msg})")
                    }
                    _ => msg.clone(),
                };
                return target_result(false, Some(reason), String::new(), msg, &[], Value::Null);
            }
            return failure(msg);
        }
    };
    let m = &p.module;
    let mut uniform_blocks = Vec::new();
    let mut storage_blocks = Vec::new();
    let mut uniforms: Vec<_> = refl.uniforms.iter().collect();
    uniforms.sort_by_key(|(h, n)| (m.global_variables[**h].binding.map(|b| (b.group, b.binding)), (*n).clone()));
    for (h, name) in uniforms {
        let var = &m.global_variables[*h];
        let Some(b) = var.binding else { continue };
        let entry = json!({"name": name, "set": b.group, "binding": b.binding, "variable": var.name});
        match var.space {
            AddressSpace::Uniform => uniform_blocks.push(entry),
            AddressSpace::Storage { .. } => {
                let mut e = entry;
                e["gl_binding"] = json!(gl_bindings.get(&(b.group, b.binding)));
                storage_blocks.push(e)
            }
            _ => {}
        }
    }
    let mut samplers = Vec::new();
    let mut images = Vec::new();
    let mut mapping: Vec<_> = refl.texture_mapping.iter().collect();
    mapping.sort_by(|a, b| a.0.cmp(b.0));
    for (name, tm) in mapping {
        let tex = &m.global_variables[tm.texture];
        let is_storage = matches!(m.types[tex.ty].inner, TypeInner::Image { class: ImageClass::Storage { .. }, .. });
        if is_storage {
            let gl = tex.binding.and_then(|b| gl_bindings.get(&(b.group, b.binding)));
            images.push(json!({"name": name, "image": rb_pair(m, tm.texture), "variable": tex.name, "gl_binding": gl}));
        } else {
            samplers.push(json!({
                "name": name,
                "texture": rb_pair(m, tm.texture),
                "sampler": tm.sampler.map(|s| rb_pair(m, s)).unwrap_or(Value::Null),
                "texture_variable": tex.name,
                "sampler_variable": tm.sampler.map(|s| json!(m.global_variables[s].name)).unwrap_or(Value::Null),
            }));
        }
    }
    let push_constant = refl
        .immediates_items
        .first()
        .map(|_| {
            // naga emulates push constants with a plain uniform; every item is
            // `<uniform name>.<member path>`, so the name before the first '.' is the uniform.
            let names: BTreeSet<String> = refl
                .immediates_items
                .iter()
                .map(|i| i.access_path.split(['.', '[']).next().unwrap_or("").to_string())
                .collect();
            json!(names.into_iter().next())
        })
        .unwrap_or(Value::Null);
    let push_items: Vec<Value> = refl
        .immediates_items
        .iter()
        .map(|i| json!({"name": i.access_path, "offset": i.offset, "size": i.size_bytes, "type": glsl_uniform_type(&i.ty)}))
        .collect();
    // naga names every user varying `_<from>2<to>_location<N>` (`_p2vs_`: vertex attributes,
    // `_vs2fs_`: vertex -> fragment, `_fs2p_`: fragment outputs); ES 300 declares the varyings
    // without locations, so GL links them by these names.
    static IO_RE: std::sync::OnceLock<Regex> = std::sync::OnceLock::new();
    let io_re = IO_RE.get_or_init(|| Regex::new(
        r"^(?:layout\(location = (\d+)[^)]*\) )?(?:(?:smooth|flat|noperspective|centroid|sample) )*(in|out) (?:(?:highp|mediump|lowp) )?\w+ (_\w+?_location(\d+))(?:\[\d+\])?;$",
    )
    .unwrap());
    let mut ins: Vec<(u32, Value)> = Vec::new();
    let mut outs: Vec<(u32, Value)> = Vec::new();
    for line in text.lines() {
        if let Some(c) = io_re.captures(line) {
            let loc: u32 = c[4].parse().unwrap_or(0);
            let explicit = c.get(1).is_some();
            let e = json!({"name": &c[3], "location": loc, "explicit_location": explicit});
            if &c[2] == "in" { ins.push((loc, e)) } else { outs.push((loc, e)) }
        }
    }
    ins.sort_by_key(|(l, _)| *l);
    outs.sort_by_key(|(l, _)| *l);
    let ins: Vec<Value> = ins.into_iter().map(|(_, v)| v).collect();
    let outs: Vec<Value> = outs.into_iter().map(|(_, v)| v).collect();
    let (attributes, varyings) = match stage {
        Stage::Vert => (json!(ins), json!({"inputs": [], "outputs": outs})),
        _ => (json!([]), json!({"inputs": ins, "outputs": outs})),
    };
    let bindings = json!({
        "uniform_blocks": uniform_blocks,
        "storage_blocks": storage_blocks,
        "samplers": samplers,
        "images": images,
        "push_constant": push_constant,
        "push_constant_items": push_items,
        "attributes": attributes,
        "varyings": varyings,
    });
    let c = validating(|| ffi::compile(stage, &text, &format!("naga.{version}es.{}", stage.as_str()), "", 0));
    target_result(c.ok, None, text, c.log, if c.ok { &["glslang-es"] } else { &[] }, bindings)
}

// ---------------------------------------------------------------------------------------
// Dispatch per target with panic isolation.

pub const TARGETS: [&str; 4] = ["wgsl", "hlsl", "glsl300es", "glsl310es"];

pub fn translate_target(p: &Parsed, stage: Stage, target: &str) -> Value {
    match guard(|| match target {
        "wgsl" => to_wgsl(p),
        "hlsl" => to_hlsl(p.baked.as_deref().unwrap_or(p), stage),
        "glsl300es" => to_glsl_es(p.baked.as_deref().unwrap_or(p), stage, 300),
        "glsl310es" => to_glsl_es(p.baked.as_deref().unwrap_or(p), stage, 310),
        other => failure(format!("unknown target {other:?} (known: {})", TARGETS.join(", "))),
    }) {
        Ok(v) => v,
        Err(panic) => failure(format!("naga panicked: {panic}")),
    }
}

// ---------------------------------------------------------------------------------------
// WGSL -> SPIR-V

pub fn wgsl_to_spirv(source: &str, stage: Option<Stage>) -> Result<(Vec<u32>, String), String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    let info = Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(&module)
        .map_err(|e| e.emit_to_string(source))?;
    let ep_index = find_entry(&module, stage)?;
    // naga's SPIR-V writer has no overrides: a WGSL runtime's module gets their defaults
    let (module, info) = if module.overrides.is_empty() {
        (module, info)
    } else {
        let ep = &module.entry_points[ep_index];
        let (m, i) = naga::back::pipeline_constants::process_overrides(&module, &info, Some((ep.stage, &ep.name)), &Default::default())
            .map_err(|e| format!("naga could not apply the overrides' defaults: {}", error_chain(&e)))?;
        (m.into_owned(), i.into_owned())
    };
    let ep = &module.entry_points[ep_index];
    let options = spv_out::Options {
        lang_version: (1, 3),
        flags: spv_out::WriterFlags::ADJUST_COORDINATE_SPACE
            | spv_out::WriterFlags::LABEL_VARYINGS
            | spv_out::WriterFlags::CLAMP_FRAG_DEPTH,
        fake_missing_bindings: true,
        ..Default::default()
    };
    let pipeline = spv_out::PipelineOptions { shader_stage: ep.stage, entry_point: ep.name.clone() };
    let words = spv_out::write_vec(&module, &info, &options, Some(&pipeline))
        .map_err(|e| format!("naga spv-out: {}", error_chain(&e)))?;
    Ok((words, String::new()))
}

pub fn reflection_of(p: &Parsed) -> Result<Value, String> {
    crate::reflect::reflect(&p.module, &p.info, p.ep_index, &p.spv)
}

