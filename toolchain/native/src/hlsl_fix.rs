//! Rewrites of naga's HLSL that glslang 12's HLSL front end needs. They are applied to a
//! copy that only glslang sees (HLSL validation and `hlsl_to_spirv`); the shipped HLSL text
//! is never rewritten.

use std::collections::{BTreeMap, HashMap, HashSet};

use regex::Regex;

/// Where toonflect asks naga to put the D3D12 sampler heaps, the per-group sampler index
/// arrays and the push-constant ("immediates") block. See docs/native-protocol.md.
pub const SAMPLER_HEAP_REGISTER: u32 = 0;
pub const SAMPLER_HEAP_SPACE: u8 = 250;
pub const COMPARISON_SAMPLER_HEAP_REGISTER: u32 = 0;
pub const COMPARISON_SAMPLER_HEAP_SPACE: u8 = 251;
pub const SAMPLER_HEAP_SIZE: u32 = 2048;
/// Group G's index array is `StructuredBuffer<uint> nagaGroupGSamplerIndexArray` at
/// register(t<G>, space252).
pub const SAMPLER_INDEX_ARRAY_SPACE: u8 = 252;
pub const IMMEDIATES_REGISTER: u32 = 0;
pub const IMMEDIATES_SPACE: u8 = 254;

const REGISTER: usize = 0;
const HEAP_DECL: usize = 1;
const INDEX_ARRAY_DECL: usize = 2;
const HEAP_SAMPLER: usize = 3;
const REGISTER_SUFFIX: usize = 4;
const RW_TEXTURE: usize = 5;
const ZERO_ARRAY: usize = 6;
const FN_START: usize = 7;
const DIGITS: usize = 8;
const FN_NAME: usize = 9;
const STATIC_INIT: usize = 10;
const CALL: usize = 11;
const LOC_SEMANTIC: usize = 12;
const LOC_PARAM: usize = 13;

/// The fixed patterns of this module (indexed by the constants above), compiled once per process.
fn re(i: usize) -> &'static Regex {
    static ALL: std::sync::OnceLock<Vec<Regex>> = std::sync::OnceLock::new();
    &ALL.get_or_init(|| {
        [
            r"register\(\s*([a-z])(\d+)\s*(?:,\s*space(\d+)\s*)?\)",
            r"^(SamplerState|SamplerComparisonState)\s+(nagaSamplerHeap|nagaComparisonSamplerHeap)\[\d+\]\s*:\s*register\(.*\);\s*$",
            r"^StructuredBuffer<uint>\s+(nagaGroup(\d+)SamplerIndexArray\w*)\s*:\s*(register\(.*\));\s*$",
            r"^static const (SamplerState|SamplerComparisonState)\s+(\w+)\s*=\s*(nagaSamplerHeap|nagaComparisonSamplerHeap)\[(\w+)\[(\d+)\]\];\s*$",
            r"\s*:\s*register\([^)]*\)",
            r"^(globallycoherent\s+)?RW(Texture[0-9A-Za-z]+)<([^>]*)>\s+(\w+)\s*:\s*(register\(.*\));\s*$",
            r"\((\w+)((?:\[\d+\])+)\)0\b",
            r"^[A-Za-z_][\w<>, ]*\s\w+\([^;]*\)\s*\{?\s*$",
            r"\d+",
            r"^[A-Za-z_][\w<>, ]*\s(\w+)\([^;]*\)\s*\{?\s*$",
            r"^static\s+(const\s+)?([\w<>, ]+?)\s+(\w+)((?:\[\d+\])*)\s*=\s*(.+);\s*$",
            r"\b(\w+)\s*\(",
            r"^(\s+)(\S.*\S)\s*:\s*LOC(\d+)\s*;\s*$",
            r"([(,]\s*)([^(),:\[\]]+?)\s*:\s*LOC(\d+)",
        ]
        .iter()
        .map(|p| Regex::new(p).expect("static regex"))
        .collect()
    })[i]
}

pub struct Rewritten {
    pub text: String,
    pub rewrites: Vec<String>,
    /// glslang must be run with --nsf (storage images whose format could not be determined).
    pub no_storage_format: bool,
}

/// Parses `register(x<N>[, space<M>])` into (class, N, M).
fn parse_register(s: &str) -> Option<(char, u32, u32)> {
    let re = re(REGISTER);
    let c = re.captures(s)?;
    let class = c[1].chars().next()?;
    let reg = c[2].parse().ok()?;
    let space = c.get(3).map(|m| m.as_str().parse().unwrap_or(0)).unwrap_or(0);
    Some((class, reg, space))
}

/// glslang `[[spv::format_<name>]]` names for storage texture formats written by naga as
/// `RWTexture*<unorm ...>` / `<snorm ...>`, where glslang would otherwise assume a 32-bit float
/// format from the element type alone.
fn guess_format(template: &str) -> Option<&'static str> {
    let t = template.replace(' ', "");
    Some(match t.as_str() {
        "unormfloat4" => "rgba8",
        "snormfloat4" => "rgba8snorm",
        "unormfloat2" => "rg8",
        "snormfloat2" => "rg8snorm",
        "unormfloat" => "r8",
        "snormfloat" => "r8snorm",
        _ => return None,
    })
}

/// `formats`: (set, binding) -> glslang image format name (from the naga module, or the
/// request), for storage textures.
pub fn rewrite(hlsl: &str, entry: &str, formats: &BTreeMap<(u32, u32), String>) -> Result<Rewritten, String> {
    let mut lines: Vec<String> = hlsl.lines().map(|l| l.to_string()).collect();
    let mut rewrites: Vec<String> = Vec::new();
    let mut no_storage_format = false;

    // 1. Sampler heap -> plain sampler declarations at register(s<binding>, space<set>).
    let heap_re = re(HEAP_DECL);
    let index_re = re(INDEX_ARRAY_DECL);
    let sampler_re = re(HEAP_SAMPLER);
    let mut index_groups: HashMap<String, u32> = HashMap::new();
    let mut changed = false;
    for line in lines.iter_mut() {
        if heap_re.is_match(line) {
            *line = format!("// (toonflect: removed for glslang) {line}");
            changed = true;
        } else if let Some(c) = index_re.captures(line) {
            let name = c[1].to_string();
            let group = match parse_register(&c[3]) {
                Some(('t', reg, space)) if space == SAMPLER_INDEX_ARRAY_SPACE as u32 => reg,
                _ => c[2].parse().unwrap_or(0),
            };
            index_groups.insert(name, group);
            *line = format!("// (toonflect: removed for glslang) {line}");
            changed = true;
        }
    }
    for line in lines.iter_mut() {
        if let Some(c) = sampler_re.captures(line) {
            let group = *index_groups
                .get(&c[4])
                .ok_or_else(|| format!("sampler {} reads an unknown index array {}", &c[2], &c[4]))?;
            *line = format!("{} {} : register(s{}, space{});", &c[1], &c[2], &c[5], group);
            changed = true;
        }
    }
    if lines
        .iter()
        .any(|l| !l.starts_with("//") && (l.contains("nagaSamplerHeap[") || l.contains("nagaComparisonSamplerHeap[")))
    {
        return Err("sampler binding arrays (indexed sampler heap access) are not supported by the glslang HLSL round trip".into());
    }
    if changed {
        rewrites.push("sampler_heap".into());
    }

    // 2. Push constants: the immediates cbuffer -> [[vk::push_constant]].
    let imm = format!("space{IMMEDIATES_SPACE}");
    let mut changed = false;
    for line in lines.iter_mut() {
        if (line.starts_with("ConstantBuffer<") || line.starts_with("cbuffer "))
            && line.contains(&format!("register(b{IMMEDIATES_REGISTER}, {imm})"))
        {
            let re = re(REGISTER_SUFFIX);
            *line = format!("[[vk::push_constant]] {}", re.replace(line, ""));
            changed = true;
        }
    }
    if changed {
        rewrites.push("push_constant".into());
    }

    // 3. Storage image formats.
    let rw_re = re(RW_TEXTURE);
    let mut changed = false;
    for line in lines.iter_mut() {
        if let Some(c) = rw_re.captures(line) {
            let Some((_, reg, space)) = parse_register(&c[5]) else { continue };
            let fmt = formats.get(&(space, reg)).map(|s| s.as_str()).or_else(|| guess_format(&c[3]));
            match fmt {
                Some(f) => {
                    *line = format!("[[spv::format_{f}]] {line}");
                    changed = true;
                }
                None => {
                    let t = c[3].replace(' ', "");
                    if t.starts_with("unorm") || t.starts_with("snorm") {
                        no_storage_format = true;
                    }
                }
            }
        }
    }
    if changed {
        rewrites.push("storage_image_format".into());
    }
    if no_storage_format {
        rewrites.push("no_storage_format".into());
    }

    // 4. Zero-valued arrays `(T[N])0` with N > 1: glslang 12 reads the cast as an array
    //    constructor ("array constructor needs one argument per array element"). Replace them
    //    with calls to generated helpers that fill the array in a loop.
    let zero_re = re(ZERO_ARRAY);
    let mut helpers: Vec<(usize, String)> = Vec::new(); // (insert before line, code)
    let mut made: HashSet<String> = HashSet::new();
    let fn_start_re = re(FN_START);
    for i in 0..lines.len() {
        if !zero_re.is_match(&lines[i]) {
            continue;
        }
        let caps: Vec<(String, Vec<u32>)> = zero_re
            .captures_iter(&lines[i])
            .map(|c| {
                let dims = re(DIGITS).find_iter(&c[2]).map(|m| m.as_str().parse().unwrap_or(1)).collect();
                (c[1].to_string(), dims)
            })
            .collect();
        if caps.iter().all(|(_, d)| d.len() == 1 && d[0] <= 1) {
            continue;
        }
        // Where to put helpers: before the function (or global) this line belongs to.
        let at = if lines[i].starts_with(|c: char| c.is_ascii_alphabetic()) {
            i
        } else {
            let mut j = (0..i).rev().find(|&j| fn_start_re.is_match(&lines[j])).unwrap_or(i);
            // Keep attributes such as `[numthreads(8, 8, 1)]` attached to their function.
            while j > 0 && lines[j - 1].starts_with('[') {
                j -= 1;
            }
            j
        };
        for (base, dims) in &caps {
            // Helpers for every suffix of the dimensions, innermost first.
            for k in (0..dims.len()).rev() {
                let suffix = &dims[k..];
                let hname = format!("_tf_zero_{base}_{}", suffix.iter().map(|d| d.to_string()).collect::<Vec<_>>().join("_"));
                if !made.insert(hname.clone()) {
                    continue;
                }
                let dims_str: String = suffix.iter().map(|d| format!("[{d}]")).collect();
                let elem = if suffix.len() == 1 {
                    format!("({base})0")
                } else {
                    format!("_tf_zero_{base}_{}()", suffix[1..].iter().map(|d| d.to_string()).collect::<Vec<_>>().join("_"))
                };
                helpers.push((
                    at,
                    format!(
                        "typedef {base} {hname}_t{dims_str};\n{hname}_t {hname}() {{\n    {base} r{dims_str};\n    for (int i = 0; i < {n}; ++i) {{ r[i] = {elem}; }}\n    return r;\n}}\n",
                        n = suffix[0]
                    ),
                ));
            }
        }
        let replaced = zero_re
            .replace_all(&lines[i], |c: &regex::Captures| {
                let dims: Vec<String> = re(DIGITS).find_iter(&c[2]).map(|m| m.as_str().to_string()).collect();
                if dims.len() == 1 && dims[0] == "1" {
                    c[0].to_string()
                } else {
                    format!("_tf_zero_{}_{}()", &c[1], dims.join("_"))
                }
            })
            .into_owned();
        lines[i] = replaced;
    }
    if !helpers.is_empty() {
        // Insert from the bottom so earlier indices stay valid; keep helper order per position.
        helpers.sort_by_key(|(at, _)| *at);
        let mut grouped: BTreeMap<usize, Vec<String>> = BTreeMap::new();
        for (at, code) in helpers {
            grouped.entry(at).or_default().push(code);
        }
        for (at, codes) in grouped.into_iter().rev() {
            // Innermost helpers were pushed first within one position.
            lines.insert(at, codes.join("\n"));
        }
        rewrites.push("array_zero_value".into());
        lines = lines.join("\n").lines().map(|l| l.to_string()).collect();
    }

    // 5. `static` globals initialised by a call to a function of the file (glslang 12 reports
    //    "Recursion detected" for ZeroValue*/Construct* helpers called from global
    //    initialisers): declare them without initialiser and assign at the top of the entry point.
    let fn_re = re(FN_NAME);
    let functions: HashSet<String> = lines
        .iter()
        .filter_map(|l| fn_re.captures(l).map(|c| c[1].to_string()))
        .collect();
    let static_re = re(STATIC_INIT);
    let call_re = re(CALL);
    let mut moved: Vec<String> = Vec::new();
    for line in lines.iter_mut() {
        let Some(c) = static_re.captures(line) else { continue };
        let init = c[5].to_string();
        let calls_fn = call_re.captures_iter(&init).any(|m| functions.contains(&m[1]));
        if !calls_fn {
            continue;
        }
        let (ty, name, dims) = (c[2].to_string(), c[3].to_string(), c[4].to_string());
        *line = format!("static {ty} {name}{dims};");
        moved.push(format!("    {name} = {init};"));
    }
    if !moved.is_empty() {
        let entry_re = Regex::new(&format!(r"^[A-Za-z_][\w<>, ]*\s{}\(", regex::escape(entry))).unwrap();
        let pos = lines
            .iter()
            .position(|l| entry_re.is_match(l) && !l.trim_end().ends_with(';'))
            .ok_or_else(|| format!("entry point {entry} not found in the HLSL"))?;
        let brace = (pos..lines.len())
            .find(|&i| lines[i].trim_end().ends_with('{'))
            .ok_or_else(|| format!("body of entry point {entry} not found"))?;
        for (k, m) in moved.into_iter().enumerate() {
            lines.insert(brace + 1 + k, m);
        }
        rewrites.push("static_call_init".into());
    }

    // 6. Interface locations: naga names stage inputs/outputs `: LOC<n>` after their SPIR-V
    //    location; glslang 12 ignores those semantics and numbers the members in declaration
    //    order, so a vertex stage reading locations 0 and 2 would expect 0 and 1. Pin each
    //    member to its location with `[[vk::location(n)]]`.
    let loc_re = re(LOC_SEMANTIC);
    let mut changed = false;
    let param_re = re(LOC_PARAM);
    for line in lines.iter_mut() {
        if let Some(c) = loc_re.captures(line) {
            // a struct member (entry point input/output structs)
            *line = format!("{}[[vk::location({})]] {} : LOC{};", &c[1], &c[3], &c[2], &c[3]);
            changed = true;
        } else if line.contains(": LOC") && line.contains('(') {
            // entry point parameters: `main(float3 in_position : LOC0, float2 in_uv : LOC2)`
            let new = param_re.replace_all(line, "$1[[vk::location($3)]] $2 : LOC$3").into_owned();
            changed |= new != *line;
            *line = new;
        }
    }
    if changed {
        rewrites.push("interface_location".into());
    }

    let mut text = lines.join("\n");
    text.push('\n');
    Ok(Rewritten { text, rewrites, no_storage_format })
}

/// glslang's `[[spv::format_<name>]]` spelling of a naga storage format.
pub fn glslang_format(f: naga::StorageFormat) -> Option<&'static str> {
    use naga::StorageFormat as F;
    Some(match f {
        F::R8Unorm => "r8",
        F::R8Snorm => "r8snorm",
        F::R8Uint => "r8ui",
        F::R8Sint => "r8i",
        F::R16Uint => "r16ui",
        F::R16Sint => "r16i",
        F::R16Float => "r16f",
        F::Rg8Unorm => "rg8",
        F::Rg8Snorm => "rg8snorm",
        F::Rg8Uint => "rg8ui",
        F::Rg8Sint => "rg8i",
        F::R32Uint => "r32ui",
        F::R32Sint => "r32i",
        F::R32Float => "r32f",
        F::Rg16Uint => "rg16ui",
        F::Rg16Sint => "rg16i",
        F::Rg16Float => "rg16f",
        F::Rgba8Unorm => "rgba8",
        F::Rgba8Snorm => "rgba8snorm",
        F::Rgba8Uint => "rgba8ui",
        F::Rgba8Sint => "rgba8i",
        F::Rgb10a2Unorm => "rgb10a2",
        F::Rgb10a2Uint => "rgb10a2ui",
        F::Rg11b10Ufloat => "r11fg11fb10f",
        F::Rg32Uint => "rg32ui",
        F::Rg32Sint => "rg32i",
        F::Rg32Float => "rg32f",
        F::Rgba16Uint => "rgba16ui",
        F::Rgba16Sint => "rgba16i",
        F::Rgba16Float => "rgba16f",
        F::Rgba32Uint => "rgba32ui",
        F::Rgba32Sint => "rgba32i",
        F::Rgba32Float => "rgba32f",
        F::R16Unorm => "r16",
        F::R16Snorm => "r16snorm",
        F::Rg16Unorm => "rg16",
        F::Rg16Snorm => "rg16snorm",
        F::Rgba16Unorm => "rgba16",
        F::Rgba16Snorm => "rgba16snorm",
        _ => return None,
    })
}
