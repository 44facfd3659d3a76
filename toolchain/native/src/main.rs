//! toonflect-native: glslang + SPIRV-Tools + naga in one process, driven by JSON lines.
//! See docs/native-protocol.md for the protocol.

mod ffi;
mod hlsl_fix;
mod panics;
mod reflect;
mod sampler_arrays;
mod spirv_info;
mod spirv_fill;
mod spirv_pass;
mod translate;

use std::collections::BTreeMap;
use std::io::{BufRead, Write};

use base64::Engine as _;
use serde_json::{json, Map, Value};

use ffi::Stage;

type Obj = Map<String, Value>;

fn b64() -> base64::engine::GeneralPurpose {
    base64::engine::general_purpose::STANDARD
}

fn versions() -> Value {
    json!({
        "glslang": ffi::glslang_version(),
        "glslang_package": env!("TOONFLECT_GLSLANG_PKG"),
        "glslang_glsl_version": ffi::glslang_glsl_version_string(),
        "glslang_khronos_tool_id": ffi::glslang_tool_id(),
        "spirv_tools": ffi::spirv_tools_version(),
        "spirv_tools_package": env!("TOONFLECT_SPIRV_TOOLS_PKG"),
        "naga": env!("TOONFLECT_NAGA_VERSION"),
        "native": env!("CARGO_PKG_VERSION"),
        "protocol": 1,
    })
}

fn field_str<'a>(req: &'a Obj, key: &str) -> Result<&'a str, String> {
    match req.get(key) {
        Some(Value::String(s)) => Ok(s),
        Some(_) => Err(format!("field {key:?} must be a string")),
        None => Err(format!("missing field {key:?}")),
    }
}

fn opt_str<'a>(req: &'a Obj, key: &str) -> Result<Option<&'a str>, String> {
    match req.get(key) {
        Some(Value::String(s)) => Ok(Some(s)),
        None | Some(Value::Null) => Ok(None),
        Some(_) => Err(format!("field {key:?} must be a string")),
    }
}

fn opt_bool(req: &Obj, key: &str, default: bool) -> Result<bool, String> {
    match req.get(key) {
        Some(Value::Bool(b)) => Ok(*b),
        None | Some(Value::Null) => Ok(default),
        Some(_) => Err(format!("field {key:?} must be a boolean")),
    }
}

fn stage_field(req: &Obj) -> Result<Stage, String> {
    let s = field_str(req, "stage")?;
    Stage::parse(s).ok_or_else(|| format!("unknown stage {s:?} (vert, frag, comp)"))
}

fn opt_stage(req: &Obj) -> Result<Option<Stage>, String> {
    match opt_str(req, "stage")? {
        None => Ok(None),
        Some(s) => Stage::parse(s).map(Some).ok_or_else(|| format!("unknown stage {s:?} (vert, frag, comp)")),
    }
}

fn spirv_field(req: &Obj) -> Result<Vec<u32>, String> {
    let s = field_str(req, "spirv")?;
    let bytes = b64().decode(s.trim()).map_err(|e| format!("spirv is not base64: {e}"))?;
    spirv_info::words_from_bytes(&bytes)
}

fn target_env(req: &Obj) -> Result<i32, String> {
    let env = opt_str(req, "target_env")?.unwrap_or("vulkan1.1");
    ffi::target_env_index(env).ok_or_else(|| format!("unsupported target_env {env:?}"))
}

fn encode(words: &[u32]) -> Value {
    if words.is_empty() {
        Value::Null
    } else {
        json!(b64().encode(spirv_info::bytes_from_words(words)))
    }
}

/// Milliseconds since `t0`, rounded to microseconds (only reported when a request asks).
fn ms(t0: std::time::Instant) -> f64 {
    (t0.elapsed().as_secs_f64() * 1e6).round() / 1e3
}

fn op_glsl_to_spirv(req: &Obj) -> Result<Obj, String> {
    let source = field_str(req, "source")?;
    let stage = stage_field(req)?;
    let env = opt_str(req, "target_env")?.unwrap_or("vulkan1.1");
    if env != "vulkan1.1" {
        return Err(format!("glsl_to_spirv supports target_env \"vulkan1.1\" only, not {env:?}"));
    }
    let default_name = format!("shader.{}", stage.as_str());
    let name = opt_str(req, "name")?.unwrap_or(&default_name);
    let mut flags = ffi::SPIRV;
    if opt_bool(req, "debug_info", false)? {
        flags |= ffi::DEBUG_INFO;
    }
    let c = ffi::compile(stage, source, name, "", flags);
    let mut o = Obj::new();
    o.insert("ok".into(), json!(c.ok));
    o.insert("spirv".into(), if c.ok { encode(&c.words) } else { Value::Null });
    o.insert("log".into(), json!(c.log));
    Ok(o)
}

fn op_spirv_validate(req: &Obj) -> Result<Obj, String> {
    let words = spirv_field(req)?;
    let env = target_env(req)?;
    let (ok, log) = ffi::spirv_validate(&words, env);
    let mut o = Obj::new();
    o.insert("ok".into(), json!(ok));
    o.insert("log".into(), json!(log));
    Ok(o)
}

fn op_naga_translate(req: &Obj) -> Result<Obj, String> {
    let words = spirv_field(req)?;
    let stage = opt_stage(req)?;
    let targets: Vec<String> = match req.get("targets") {
        None | Some(Value::Null) => translate::TARGETS.iter().map(|s| s.to_string()).collect(),
        Some(Value::Array(a)) => a
            .iter()
            .map(|v| v.as_str().map(|s| s.to_string()).ok_or("targets must be strings".to_string()))
            .collect::<Result<_, _>>()?,
        Some(_) => return Err("targets must be a list of strings".into()),
    };
    for t in &targets {
        if !translate::TARGETS.contains(&t.as_str()) {
            return Err(format!("unknown target {t:?} (known: {})", translate::TARGETS.join(", ")));
        }
    }
    let mut o = Obj::new();
    let t_start = std::time::Instant::now();
    let offset = match req.get("sampler_binding_offset") {
        None | Some(Value::Null) => translate::DEFAULT_SAMPLER_OFFSET,
        Some(v) => v.as_u64().and_then(|n| u32::try_from(n).ok()).ok_or("sampler_binding_offset must be a non-negative integer")?,
    };
    let parsed = match panics::guard(|| translate::parse_spirv_with(&words, stage, offset)) {
        Ok(r) => r,
        Err(p) => Err(translate::ParseFailure { message: format!("naga panicked: {p}"), unsupported: false }),
    };
    let parsed = match parsed {
        Ok(p) => p,
        Err(e) => {
            o.insert("ok".into(), json!(false));
            o.insert("log".into(), json!(e.message));
            o.insert("unsupported".into(), json!(e.unsupported));
            o.insert("reflection".into(), Value::Null);
            o.insert("outputs".into(), json!({}));
            return Ok(o);
        }
    };
    let stage = match stage {
        Some(s) => s,
        None => match parsed.module.entry_points[parsed.ep_index].stage {
            naga::ShaderStage::Vertex => Stage::Vert,
            naga::ShaderStage::Fragment => Stage::Frag,
            _ => Stage::Comp,
        },
    };
    let mut log = String::new();
    let reflection = match panics::guard(|| translate::reflection_of(&parsed)) {
        Ok(Ok(r)) => r,
        Ok(Err(e)) => {
            log.push_str(&format!("reflection failed: {e}\n"));
            Value::Null
        }
        Err(p) => {
            log.push_str(&format!("reflection panicked: {p}\n"));
            Value::Null
        }
    };
    let mut reflection = reflection;
    if !parsed.gap_fills.is_empty() {
        if let Value::Object(r) = &mut reflection {
            r.insert("gap_fills".into(), json!(parsed.gap_fills));
        }
    }
    let mut ok = !reflection.is_null();
    let mut timings = Obj::new();
    timings.insert("parse_validate_reflect".into(), json!(ms(t_start)));
    let mut outputs = Obj::new();
    // Fixed order, whatever order the request listed them in.
    for t in translate::TARGETS {
        if !targets.iter().any(|x| x == t) {
            continue;
        }
        let t0 = std::time::Instant::now();
        translate::take_validate_ms();
        let r = translate::translate_target(&parsed, stage, t);
        timings.insert(t.to_string(), json!(ms(t0)));
        let v = translate::take_validate_ms();
        timings.insert(format!("{t}_validate"), json!((v * 1e3).round() / 1e3));
        let t_ok = r["ok"].as_bool().unwrap_or(false);
        let unsupported = !r["unsupported"].is_null();
        if !t_ok && !unsupported {
            ok = false;
        }
        outputs.insert(t.to_string(), r);
    }
    o.insert("ok".into(), json!(ok));
    o.insert("log".into(), json!(log));
    o.insert("reflection".into(), reflection);
    o.insert("outputs".into(), Value::Object(outputs));
    o.insert("combined_samplers".into(), json!(parsed.splits.iter().map(|s| s.json()).collect::<Vec<_>>()));
    o.insert("texture_arrays".into(), json!(parsed.arrays.iter().map(|a| a.json()).collect::<Vec<_>>()));
    o.insert("spec_constants".into(), json!(parsed.spec_constants));
    o.insert("gap_fills".into(), json!(parsed.gap_fills));
    if opt_bool(req, "timing", false)? {
        o.insert("timings_ms".into(), Value::Object(timings));
    }
    Ok(o)
}

fn op_wgsl_to_spirv(req: &Obj) -> Result<Obj, String> {
    let source = field_str(req, "source")?;
    let stage = opt_stage(req)?;
    let mut o = Obj::new();
    let r = match panics::guard(|| translate::wgsl_to_spirv(source, stage)) {
        Ok(r) => r,
        Err(p) => Err(format!("naga panicked: {p}")),
    };
    match r {
        Ok((words, mut log)) => {
            let (vok, vlog) = ffi::spirv_validate(&words, 0);
            if !vok {
                log.push_str("spirv-val (vulkan1.1) of naga's SPIR-V failed:\n");
                log.push_str(&vlog);
            }
            o.insert("ok".into(), json!(vok));
            o.insert("spirv".into(), encode(&words));
            o.insert("log".into(), json!(log));
        }
        Err(e) => {
            o.insert("ok".into(), json!(false));
            o.insert("spirv".into(), Value::Null);
            o.insert("log".into(), json!(e));
        }
    }
    Ok(o)
}

fn op_hlsl_to_spirv(req: &Obj) -> Result<Obj, String> {
    let source = field_str(req, "source")?;
    let stage = stage_field(req)?;
    let entry = opt_str(req, "entry")?.unwrap_or("main");
    let invert_y = opt_bool(req, "invert_y", true)?;
    let name = opt_str(req, "name")?.unwrap_or("shader.hlsl");
    let mut formats = BTreeMap::new();
    if let Some(v) = req.get("storage_texture_formats") {
        if let Value::Array(a) = v {
            for e in a {
                let (Some(s), Some(b), Some(f)) = (e["set"].as_u64(), e["binding"].as_u64(), e["format"].as_str()) else {
                    return Err("storage_texture_formats entries need set, binding, format".into());
                };
                formats.insert((s as u32, b as u32), f.to_string());
            }
        } else if !v.is_null() {
            return Err("storage_texture_formats must be a list".into());
        }
    }
    let c = translate::hlsl_compile(source, stage, entry, invert_y, &formats, name);
    let mut o = Obj::new();
    o.insert("ok".into(), json!(c.ok));
    o.insert("spirv".into(), if c.ok { encode(&c.words) } else { Value::Null });
    o.insert("log".into(), json!(c.log));
    o.insert("rewrites".into(), json!(c.rewrites));
    if opt_bool(req, "return_rewritten", false)? {
        o.insert("rewritten_source".into(), json!(c.rewritten));
    }
    Ok(o)
}

fn op_glsl_es_check(req: &Obj) -> Result<Obj, String> {
    let source = field_str(req, "source")?;
    let stage = stage_field(req)?;
    let default_name = format!("shader.{}", stage.as_str());
    let name = opt_str(req, "name")?.unwrap_or(&default_name);
    let c = ffi::compile(stage, source, name, "", 0);
    let mut o = Obj::new();
    o.insert("ok".into(), json!(c.ok));
    o.insert("log".into(), json!(c.log));
    Ok(o)
}

fn dispatch(req: &Obj, depth: u32) -> Result<Obj, String> {
    let op = field_str(req, "op")?;
    match op {
        "glsl_to_spirv" => op_glsl_to_spirv(req),
        "spirv_validate" => op_spirv_validate(req),
        "naga_translate" => op_naga_translate(req),
        "wgsl_to_spirv" => op_wgsl_to_spirv(req),
        "hlsl_to_spirv" => op_hlsl_to_spirv(req),
        "glsl_es_check" => op_glsl_es_check(req),
        "version" => {
            let mut o = Obj::new();
            o.insert("ok".into(), json!(true));
            o.insert("versions".into(), versions());
            Ok(o)
        }
        "batch" => {
            if depth > 0 {
                return Err("batch inside batch".into());
            }
            let Some(Value::Array(items)) = req.get("requests") else {
                return Err("batch needs a list \"requests\"".into());
            };
            let mut all_ok = true;
            let responses: Vec<Value> = items.iter().map(|r| {
                let v = handle_value(r, depth + 1);
                if !v["ok"].as_bool().unwrap_or(false) {
                    all_ok = false;
                }
                v
            }).collect();
            let mut o = Obj::new();
            o.insert("ok".into(), json!(all_ok));
            o.insert("responses".into(), json!(responses));
            Ok(o)
        }
        other => Err(format!("unknown op {other:?}")),
    }
}

fn error_response(id: Value, e: String) -> Value {
    json!({"id": id, "ok": false, "error": e})
}

fn handle_value(req: &Value, depth: u32) -> Value {
    let Value::Object(req) = req else {
        return error_response(Value::Null, "request must be a JSON object".into());
    };
    let id = req.get("id").cloned().unwrap_or(Value::Null);
    let t0 = std::time::Instant::now();
    match panics::guard(|| dispatch(req, depth)) {
        Ok(Ok(body)) => {
            let mut o = Obj::new();
            o.insert("id".into(), id);
            o.extend(body);
            if req.get("timing") == Some(&Value::Bool(true)) {
                o.insert("time_ms".into(), json!(ms(t0)));
            }
            Value::Object(o)
        }
        Ok(Err(e)) => error_response(id, e),
        Err(p) => error_response(id, format!("internal panic: {p}")),
    }
}

fn handle_line(line: &str) -> Value {
    match serde_json::from_str::<Value>(line) {
        Ok(v) => handle_value(&v, 0),
        Err(e) => error_response(Value::Null, format!("bad JSON request: {e}")),
    }
}

fn serve() -> i32 {
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    let mut input = stdin.lock();
    let mut buf: Vec<u8> = Vec::new();
    loop {
        buf.clear();
        match input.read_until(b'\n', &mut buf) {
            Ok(0) => return 0,
            Ok(_) => {}
            Err(e) => {
                eprintln!("toonflect-native: reading stdin: {e}");
                return 1;
            }
        }
        let line = String::from_utf8_lossy(&buf);
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let resp = handle_line(line);
        let mut text = serde_json::to_string(&resp).unwrap_or_else(|e| {
            format!("{{\"id\":null,\"ok\":false,\"error\":\"could not encode response: {e}\"}}")
        });
        text.push('\n');
        let mut out = stdout.lock();
        if out.write_all(text.as_bytes()).and_then(|_| out.flush()).is_err() {
            return 0; // reader went away
        }
    }
}

fn main() {
    panics::install_hook();
    let cmd = std::env::args().nth(1).unwrap_or_default();
    match cmd.as_str() {
        "version" | "--version" => {
            println!("{}", versions());
        }
        "serve" => {
            if !ffi::init() {
                eprintln!("toonflect-native: glslang InitializeProcess failed");
                std::process::exit(1);
            }
            std::process::exit(serve());
        }
        _ => {
            eprintln!("usage: toonflect-native version | serve");
            std::process::exit(2);
        }
    }
}
