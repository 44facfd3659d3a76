//! SPIR-V passes applied to naga's *input* only (the shipped SPIR-V stays glslang's).
//!
//! Contract
//! - `split_combined` rewrites every combined image sampler (`OpTypeSampledImage` variables
//!   and function parameters that take them; arrays of them were made one variable per
//!   element by `sampler_arrays::scalarize` before) into a separate image and sampler, because naga 30's SPIR-V reader has no combined image
//!   samplers ("invalid id"). The image keeps the variable's id, name, set and binding; the
//!   sampler is a new variable `<name>_sampler` in the same set at binding
//!   `binding + sampler_offset` (new types are declared where `order_globals` puts them).
//!   Each `OpLoad` of a combined sampler becomes a load of both
//!   and an `OpSampledImage` with the original result id, so every user of the value is
//!   unchanged. A use the pass does not know (a copy, an array, a runtime array) is an
//!   error naming the construct, never a wrong module.
//! - `fold_spec_constants` turns every specialization constant into an ordinary constant of
//!   its default value (`OpSpecConstantOp` evaluated for the integer and boolean operations
//!   the SPIR-V spec allows in shaders), removes the `SpecId` decorations and writes the
//!   folded workgroup size into `OpExecutionMode LocalSize`. It is used where naga cannot
//!   keep a specialization constant as a WGSL `override` (array sizes, `SpecConstantOp`,
//!   `local_size_x_id`), and the manifest records the folded values.
//! - `spec_constants` lists the module's specialization constants (SpecId, name, type,
//!   default) without changing it.
//! - `order_globals` puts every module-scope declaration after what it uses
//!   (`split_combined` adds declarations and reuses glslang's, some declared late).
//! All are deterministic: the same input words give the same output words.

use std::collections::{BTreeMap, HashMap};

use serde_json::{json, Value};

const OP_NAME: u32 = 5;
const OP_EXECUTION_MODE: u32 = 16;
const OP_TYPE_BOOL: u32 = 20;
const OP_TYPE_INT: u32 = 21;
const OP_TYPE_FLOAT: u32 = 22;
const OP_TYPE_SAMPLER: u32 = 26;
const OP_TYPE_SAMPLED_IMAGE: u32 = 27;
const OP_TYPE_ARRAY: u32 = 28;
const OP_TYPE_RUNTIME_ARRAY: u32 = 29;
const OP_TYPE_POINTER: u32 = 32;
const OP_TYPE_FUNCTION: u32 = 33;
const OP_CONSTANT_TRUE: u32 = 41;
const OP_CONSTANT_FALSE: u32 = 42;
const OP_CONSTANT: u32 = 43;
const OP_CONSTANT_COMPOSITE: u32 = 44;
const OP_SPEC_CONSTANT_TRUE: u32 = 48;
const OP_SPEC_CONSTANT_FALSE: u32 = 49;
const OP_SPEC_CONSTANT: u32 = 50;
const OP_SPEC_CONSTANT_COMPOSITE: u32 = 51;
const OP_SPEC_CONSTANT_OP: u32 = 52;
const OP_FUNCTION: u32 = 54;
const OP_FUNCTION_PARAMETER: u32 = 55;
const OP_FUNCTION_CALL: u32 = 57;
const OP_VARIABLE: u32 = 59;
const OP_LOAD: u32 = 61;
const OP_DECORATE: u32 = 71;
const OP_SAMPLED_IMAGE: u32 = 86;
const OP_EXECUTION_MODE_ID: u32 = 331;
const DEC_SPEC_ID: u32 = 1;
const DEC_BUILTIN: u32 = 11;
const DEC_BINDING: u32 = 33;
const DEC_DESCRIPTOR_SET: u32 = 34;
const BUILTIN_WORKGROUP_SIZE: u32 = 25;
const SC_UNIFORM_CONSTANT: u32 = 0;
const MODE_LOCAL_SIZE: u32 = 17;
const MODE_LOCAL_SIZE_ID: u32 = 38;

pub(crate) type Inst = Vec<u32>;

pub(crate) fn op(i: &Inst) -> u32 {
    i[0] & 0xffff
}

pub(crate) fn make(opcode: u32, operands: &[u32]) -> Inst {
    let mut v = Vec::with_capacity(operands.len() + 1);
    v.push(((operands.len() as u32 + 1) << 16) | opcode);
    v.extend_from_slice(operands);
    v
}

pub(crate) fn parse(words: &[u32]) -> Result<(Vec<u32>, Vec<Inst>), String> {
    if words.len() < 5 || words[0] != 0x0723_0203 {
        return Err("not a SPIR-V module".into());
    }
    let mut insts = Vec::new();
    let mut i = 5;
    while i < words.len() {
        let len = (words[i] >> 16) as usize;
        if len == 0 || i + len > words.len() {
            return Err(format!("malformed SPIR-V instruction at word {i}"));
        }
        insts.push(words[i..i + len].to_vec());
        i += len;
    }
    Ok((words[..5].to_vec(), insts))
}

pub(crate) fn assemble(mut header: Vec<u32>, bound: u32, insts: &[Inst]) -> Vec<u32> {
    header[3] = bound;
    let mut out = header;
    for i in insts {
        out.extend_from_slice(i);
    }
    out
}

pub(crate) fn literal_string(words: &[u32]) -> String {
    let mut bytes = Vec::new();
    'outer: for w in words {
        for b in w.to_le_bytes() {
            if b == 0 {
                break 'outer;
            }
            bytes.push(b);
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

pub(crate) fn string_words(s: &str) -> Vec<u32> {
    let mut bytes = s.as_bytes().to_vec();
    bytes.push(0);
    while bytes.len() % 4 != 0 {
        bytes.push(0);
    }
    bytes.chunks(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect()
}

/// One combined image sampler that was split (for the manifest).
pub struct Split {
    pub name: String,
    pub set: u32,
    pub binding: u32,
    pub sampler_binding: u32,
}

impl Split {
    pub fn json(&self) -> Value {
        json!({"name": self.name, "set": self.set, "binding": self.binding,
               "sampler_binding": self.sampler_binding})
    }
}

struct Splitter {
    bound: u32,
    sampled_image: HashMap<u32, u32>,            // SI type -> image type
    pointers: HashMap<u32, (u32, u32)>,          // pointer type -> (storage class, pointee)
    pointer_of: HashMap<(u32, u32), u32>,        // (storage class, pointee) -> first pointer type
    sampler_type: Option<u32>,
    new_types: Vec<Inst>,                        // declared before the first function
}

impl Splitter {
    fn fresh(&mut self) -> u32 {
        let id = self.bound;
        self.bound += 1;
        id
    }

    /// Whether a (non-pointer) type is a combined sampler.
    fn combined(&self, t: u32) -> bool {
        self.sampled_image.contains_key(&t)
    }

    fn combined_ptr(&self, t: u32) -> bool {
        matches!(self.pointers.get(&t), Some((_, p)) if self.combined(*p))
    }

    /// The module's OpTypeSampler, declared if it has none.
    fn sampler(&mut self) -> u32 {
        if let Some(s) = self.sampler_type {
            return s;
        }
        let s = self.fresh();
        self.new_types.push(make(OP_TYPE_SAMPLER, &[s]));
        self.sampler_type = Some(s);
        s
    }

    /// (image-side, sampler-side) type of a combined type.
    fn sides(&mut self, t: u32) -> (u32, u32) {
        (self.sampled_image[&t], self.sampler())
    }

    fn pointer(&mut self, sc: u32, pointee: u32) -> u32 {
        if let Some(p) = self.pointer_of.get(&(sc, pointee)) {
            return *p;
        }
        let p = self.fresh();
        self.new_types.push(make(OP_TYPE_POINTER, &[p, sc, pointee]));
        self.pointer_of.insert((sc, pointee), p);
        self.pointers.insert(p, (sc, pointee));
        p
    }

    /// (image-side, sampler-side) pointer types of a pointer to a combined type.
    fn ptr_sides(&mut self, ptr: u32) -> (u32, u32) {
        let (sc, pointee) = self.pointers[&ptr];
        let (i, s) = self.sides(pointee);
        (self.pointer(sc, i), self.pointer(sc, s))
    }
}

/// Splits combined image samplers; returns None when the module has none.
pub fn split_combined(words: &[u32], sampler_offset: u32) -> Result<Option<(Vec<u32>, Vec<Split>)>, String> {
    // malformed words are left to naga's reader, which names the problem
    let Ok((header, insts)) = parse(words) else { return Ok(None) };
    if !insts.iter().any(|i| op(i) == OP_TYPE_SAMPLED_IMAGE) {
        return Ok(None);
    }
    let mut sp = Splitter {
        bound: header[3],
        sampled_image: HashMap::new(),
        pointers: HashMap::new(),
        pointer_of: HashMap::new(),
        sampler_type: None,
        new_types: Vec::new(),
    };
    let mut names: HashMap<u32, String> = HashMap::new();
    let mut sets: HashMap<u32, u32> = HashMap::new();
    let mut bindings: HashMap<u32, u32> = HashMap::new();
    let mut constants: HashMap<u32, u32> = HashMap::new();
    for i in &insts {
        match op(i) {
            OP_NAME => {
                names.insert(i[1], literal_string(&i[2..]));
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_DESCRIPTOR_SET => {
                sets.insert(i[1], i[3]);
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_BINDING => {
                bindings.insert(i[1], i[3]);
            }
            OP_TYPE_SAMPLER => sp.sampler_type = sp.sampler_type.or(Some(i[1])),
            OP_TYPE_SAMPLED_IMAGE => {
                sp.sampled_image.insert(i[1], i[2]);
            }
            OP_TYPE_ARRAY if sp.sampled_image.contains_key(&i[2]) => {
                return Err("an array of combined image samplers left by sampler_arrays (not supported here)".into());
            }
            OP_TYPE_RUNTIME_ARRAY if sp.sampled_image.contains_key(&i[2]) => {
                return Err(format!(
                    "runtime-sized array of combined image samplers{} (descriptor indexing) is not supported",
                    names.get(&i[1]).map(|n| format!(" '{n}'")).unwrap_or_default()
                ));
            }
            OP_TYPE_POINTER => {
                sp.pointers.insert(i[1], (i[2], i[3]));
                sp.pointer_of.entry((i[2], i[3])).or_insert(i[1]);
            }
            OP_CONSTANT if i.len() >= 4 => {
                constants.insert(i[2], i[3]);
            }
            _ => {}
        }
    }
    // Taken bindings per set, to refuse a split sampler landing on a used binding.
    let mut taken: BTreeMap<(u32, u32), String> = BTreeMap::new();
    for (id, b) in &bindings {
        if let Some(s) = sets.get(id) {
            taken.insert((*s, *b), names.get(id).cloned().unwrap_or_else(|| format!("%{id}")));
        }
    }
    // split pointer id -> sampler-side id
    let mut split_ids: HashMap<u32, u32> = HashMap::new();
    let mut splits = Vec::new();
    let mut out: Vec<Inst> = Vec::with_capacity(insts.len() + 16);
    let mut extra_decor: Vec<Inst> = Vec::new();
    let mut extra_names: Vec<Inst> = Vec::new();
    for inst in &insts {
        let o = op(inst);
        match o {
            OP_TYPE_FUNCTION if inst[3..].iter().any(|p| sp.combined_ptr(*p)) => {
                let mut operands = vec![inst[1], inst[2]];
                for p in &inst[3..] {
                    if sp.combined_ptr(*p) {
                        let (pi, ps) = sp.ptr_sides(*p);
                        operands.push(pi);
                        operands.push(ps);
                    } else if sp.combined(*p) {
                        return Err("a combined image sampler passed by value to a function is not supported".into());
                    } else {
                        operands.push(*p);
                    }
                }
                out.push(make(OP_TYPE_FUNCTION, &operands));
            }
            OP_VARIABLE if sp.combined_ptr(inst[1]) => {
                if inst[3] != SC_UNIFORM_CONSTANT {
                    return Err("a combined image sampler outside UniformConstant storage is not supported".into());
                }
                let var = inst[2];
                let name = names.get(&var).cloned().unwrap_or_else(|| format!("_{var}"));
                let (pi, ps) = sp.ptr_sides(inst[1]);
                let s = sp.fresh();
                let mut v = inst.clone();
                v[1] = pi;
                out.push(v);
                out.push(make(OP_VARIABLE, &[ps, s, SC_UNIFORM_CONSTANT]));
                split_ids.insert(var, s);
                let (Some(&set), Some(&binding)) = (sets.get(&var), bindings.get(&var)) else {
                    return Err(format!("combined image sampler '{name}' has no set/binding"));
                };
                let sb = binding + sampler_offset;
                if let Some(other) = taken.get(&(set, sb)) {
                    return Err(format!(
                        "combined image sampler '{name}' (set {set}, binding {binding}): its split sampler would take binding {sb}, which '{other}' uses (choose another --sampler-binding-offset)"
                    ));
                }
                taken.insert((set, sb), format!("{name}_sampler"));
                splits.push(Split { name: name.clone(), set, binding, sampler_binding: sb });
                extra_decor.push(make(OP_DECORATE, &[s, DEC_DESCRIPTOR_SET, set]));
                extra_decor.push(make(OP_DECORATE, &[s, DEC_BINDING, sb]));
                let mut nm = vec![s];
                nm.extend(string_words(&format!("{name}_sampler")));
                extra_names.push(make(OP_NAME, &nm));
            }
            OP_FUNCTION_PARAMETER if sp.combined_ptr(inst[1]) => {
                let (pi, ps) = sp.ptr_sides(inst[1]);
                let s = sp.fresh();
                out.push(make(OP_FUNCTION_PARAMETER, &[pi, inst[2]]));
                out.push(make(OP_FUNCTION_PARAMETER, &[ps, s]));
                split_ids.insert(inst[2], s);
            }
            OP_FUNCTION_PARAMETER if sp.combined(inst[1]) => {
                return Err("a combined image sampler passed by value to a function is not supported".into());
            }
            OP_LOAD if split_ids.contains_key(&inst[3]) => {
                let ty = inst[1];
                let Some(&img) = sp.sampled_image.get(&ty) else {
                    return Err("a load of a combined image sampler as another type".into());
                };
                let smp = sp.sampler();
                let (li, ls) = (sp.fresh(), sp.fresh());
                let mut a = make(OP_LOAD, &[img, li, inst[3]]);
                a.extend_from_slice(&inst[4..]);
                out.push(a);
                out.push(make(OP_LOAD, &[smp, ls, split_ids[&inst[3]]]));
                out.push(make(OP_SAMPLED_IMAGE, &[ty, inst[2], li, ls]));
            }
            OP_FUNCTION_CALL if inst[4..].iter().any(|a| split_ids.contains_key(a)) => {
                let mut operands = inst[1..4].to_vec();
                for a in &inst[4..] {
                    operands.push(*a);
                    if let Some(s) = split_ids.get(a) {
                        operands.push(*s);
                    }
                }
                out.push(make(OP_FUNCTION_CALL, &operands));
            }
            _ => {
                // any other instruction that takes a split pointer would see half of it
                let operand_start = match o {
                    OP_NAME | OP_DECORATE | 72 | 15 | OP_EXECUTION_MODE => usize::MAX,
                    _ => 1,
                };
                if operand_start != usize::MAX && inst[operand_start..].iter().any(|w| split_ids.contains_key(w)) {
                    return Err(format!("combined image sampler used by SPIR-V opcode {o} (not split by toonflect)"));
                }
                out.push(inst.clone());
            }
        }
    }
    // New types before the first function, names and decorations after the others;
    // order_globals then puts every declaration after what it uses.
    let end = out.iter().position(|i| op(i) == OP_FUNCTION).unwrap_or(out.len());
    out.splice(end..end, std::mem::take(&mut sp.new_types));
    let at = out.iter().rposition(|i| op(i) == OP_DECORATE || op(i) == 72).map(|p| p + 1)
        .ok_or("no decorations in a module with combined samplers")?;
    out.splice(at..at, extra_decor);
    if let Some(n) = out.iter().rposition(|i| op(i) == OP_NAME).map(|p| p + 1) {
        out.splice(n..n, extra_names);
    }
    Ok(Some((order_globals(&assemble(header, sp.bound, &out)), splits)))
}

// ---------------------------------------------------------------------------------------
// Specialization constants

struct Spec {
    spec_id: Option<u32>,
    name: Option<String>,
    ty: u32,
}

fn type_kind(types: &HashMap<u32, Inst>, t: u32) -> &'static str {
    match types.get(&t).map(|i| (op(i), i.get(3).copied())) {
        Some((OP_TYPE_BOOL, _)) => "bool",
        Some((OP_TYPE_INT, Some(1))) => "i32",
        Some((OP_TYPE_INT, _)) => "u32",
        Some((OP_TYPE_FLOAT, _)) => "f32",
        _ => "composite",
    }
}

fn value_json(kind: &str, w: u32) -> Value {
    match kind {
        "bool" => json!(w != 0),
        "i32" => json!(w as i32),
        "u32" => json!(w),
        "f32" => json!(f32::from_bits(w) as f64),
        _ => Value::Null,
    }
}

/// Specialization constants (SpecId, name, type, default) and whether naga can keep them
/// as overrides (false when one sizes an array, is an `OpSpecConstantOp`, or sets the
/// workgroup size).
pub fn spec_constants(words: &[u32]) -> Result<(Vec<Value>, bool), String> {
    let Ok((_, insts)) = parse(words) else { return Ok((vec![], true)) };
    let info = scan_spec(&insts);
    let mut list = Vec::new();
    for (id, s) in &info.specs {
        let Some(spec_id) = s.spec_id else { continue };
        let kind = type_kind(&info.types, s.ty);
        list.push(json!({"id": spec_id, "name": s.name, "type": kind,
                         "default": info.scalars.get(id).map(|w| value_json(kind, *w)).unwrap_or(Value::Null)}));
    }
    list.sort_by_key(|v| v["id"].as_u64());
    Ok((list, !info.needs_fold))
}

struct SpecInfo {
    specs: BTreeMap<u32, Spec>,
    scalars: HashMap<u32, u32>,     // default value words of scalar (spec) constants
    types: HashMap<u32, Inst>,
    needs_fold: bool,
}

fn scan_spec(insts: &[Inst]) -> SpecInfo {
    let mut names = HashMap::new();
    let mut spec_ids = HashMap::new();
    let mut builtin_wg = false;
    let mut specs = BTreeMap::new();
    let mut scalars = HashMap::new();
    let mut types = HashMap::new();
    let mut needs_fold = false;
    for i in insts {
        match op(i) {
            OP_NAME => {
                names.insert(i[1], literal_string(&i[2..]));
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_SPEC_ID => {
                spec_ids.insert(i[1], i[3]);
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_BUILTIN && i[3] == BUILTIN_WORKGROUP_SIZE => builtin_wg = true,
            OP_EXECUTION_MODE_ID if i.len() >= 3 && i[2] == MODE_LOCAL_SIZE_ID => needs_fold = true,
            OP_TYPE_BOOL | OP_TYPE_INT | OP_TYPE_FLOAT => {
                types.insert(i[1], i.clone());
            }
            OP_CONSTANT if i.len() >= 4 => {
                scalars.insert(i[2], i[3]);
            }
            OP_CONSTANT_TRUE => {
                scalars.insert(i[2], 1);
            }
            OP_CONSTANT_FALSE => {
                scalars.insert(i[2], 0);
            }
            OP_SPEC_CONSTANT_TRUE | OP_SPEC_CONSTANT_FALSE | OP_SPEC_CONSTANT | OP_SPEC_CONSTANT_COMPOSITE | OP_SPEC_CONSTANT_OP => {
                let v = match op(i) {
                    OP_SPEC_CONSTANT_TRUE => Some(1),
                    OP_SPEC_CONSTANT_FALSE => Some(0),
                    OP_SPEC_CONSTANT => i.get(3).copied(),
                    _ => None,
                };
                if let Some(v) = v {
                    scalars.insert(i[2], v);
                }
                if op(i) == OP_SPEC_CONSTANT_OP {
                    needs_fold = true;
                }
                specs.insert(i[2], Spec { spec_id: spec_ids.get(&i[2]).copied(), name: names.get(&i[2]).cloned(), ty: i[1] });
            }
            OP_TYPE_ARRAY if i.len() >= 4 && specs.contains_key(&i[3]) => needs_fold = true,
            _ => {}
        }
    }
    if builtin_wg && !specs.is_empty() {
        needs_fold = true;
    }
    SpecInfo { specs, scalars, types, needs_fold }
}

fn eval_spec_op(opcode: u32, a: &[u32], is_bool_result: bool) -> Option<u32> {
    let x = |k: usize| a.get(k).copied();
    let (p, q) = (x(0)?, x(1).unwrap_or(0));
    let b = |v: bool| v as u32;
    let v = match opcode {
        126 => (p as i32).wrapping_neg() as u32,               // SNegate
        200 => !p,                                             // Not
        113 | 114 => p,                                        // UConvert / SConvert (32-bit)
        128 => p.wrapping_add(q),
        130 => p.wrapping_sub(q),
        132 => p.wrapping_mul(q),
        134 => p.checked_div(q)?,
        135 => (p as i32).checked_div(q as i32)? as u32,
        137 => p.checked_rem(q)?,
        138 => (p as i32).checked_rem(q as i32)? as u32,
        139 => {
            let (p, q) = (p as i32, q as i32);
            let r = p.checked_rem(q)?;
            (if r != 0 && (r < 0) != (q < 0) { r + q } else { r }) as u32
        }
        194 => p.checked_shr(q).unwrap_or(0),
        195 => ((p as i32) >> q.min(31)) as u32,
        196 => p.checked_shl(q).unwrap_or(0),
        197 => p | q,
        198 => p ^ q,
        199 => p & q,
        164 => b((p != 0) == (q != 0)),
        165 => b((p != 0) != (q != 0)),
        166 => b(p != 0 || q != 0),
        167 => b(p != 0 && q != 0),
        168 => b(p == 0),
        169 => if p != 0 { q } else { x(2)? },
        170 => b(p == q),
        171 => b(p != q),
        172 => b(p > q),
        173 => b((p as i32) > (q as i32)),
        174 => b(p >= q),
        175 => b((p as i32) >= (q as i32)),
        176 => b(p < q),
        177 => b((p as i32) < (q as i32)),
        178 => b(p <= q),
        179 => b((p as i32) <= (q as i32)),
        _ => return None,
    };
    Some(if is_bool_result { (v != 0) as u32 } else { v })
}

/// Folds every specialization constant to its default; returns None when there are none.
pub fn fold_spec_constants(words: &[u32]) -> Result<Option<Vec<u32>>, String> {
    let (header, insts) = parse(words)?;
    let info = scan_spec(&insts);
    if info.specs.is_empty() {
        return Ok(None);
    }
    let mut values = info.scalars.clone();
    let mut composites: HashMap<u32, Vec<u32>> = HashMap::new();
    let mut wg_id = None;
    for i in &insts {
        if op(i) == OP_DECORATE && i.len() >= 4 && i[2] == DEC_BUILTIN && i[3] == BUILTIN_WORKGROUP_SIZE {
            wg_id = Some(i[1]);
        }
    }
    let mut out: Vec<Inst> = Vec::with_capacity(insts.len());
    let mut local_size_id = Vec::new();
    for i in &insts {
        let o = op(i);
        match o {
            OP_DECORATE if i.len() >= 3 && (i[2] == DEC_SPEC_ID || (i[2] == DEC_BUILTIN && Some(i[1]) == wg_id)) => {}
            OP_EXECUTION_MODE_ID if i.len() >= 6 && i[2] == MODE_LOCAL_SIZE_ID => {
                local_size_id.push(out.len());
                out.push(i.clone());
            }
            OP_SPEC_CONSTANT_TRUE => out.push(make(OP_CONSTANT_TRUE, &i[1..])),
            OP_SPEC_CONSTANT_FALSE => out.push(make(OP_CONSTANT_FALSE, &i[1..])),
            OP_SPEC_CONSTANT => out.push(make(OP_CONSTANT, &i[1..])),
            OP_SPEC_CONSTANT_COMPOSITE => {
                composites.insert(i[2], i[3..].to_vec());
                out.push(make(OP_CONSTANT_COMPOSITE, &i[1..]));
            }
            OP_CONSTANT_COMPOSITE => {
                composites.insert(i[2], i[3..].to_vec());
                out.push(i.clone());
            }
            OP_SPEC_CONSTANT_OP => {
                let (ty, id, opcode) = (i[1], i[2], i[3]);
                let kind = type_kind(&info.types, ty);
                let v = if opcode == 81 {
                    // CompositeExtract of a constant composite: one literal index
                    i.get(4).and_then(|c| composites.get(c)).and_then(|m| i.get(5).and_then(|k| m.get(*k as usize)))
                        .and_then(|e| values.get(e).copied())
                } else if kind == "composite" || (kind == "f32" && opcode != 169) {
                    None
                } else {
                    let args: Option<Vec<u32>> = i[4..].iter().map(|a| values.get(a).copied()).collect();
                    args.and_then(|a| eval_spec_op(opcode, &a, kind == "bool"))
                };
                let Some(v) = v else {
                    return Err(format!("OpSpecConstantOp with opcode {opcode} cannot be folded by toonflect"));
                };
                values.insert(id, v);
                out.push(match kind {
                    "bool" => make(if v != 0 { OP_CONSTANT_TRUE } else { OP_CONSTANT_FALSE }, &[ty, id]),
                    _ => make(OP_CONSTANT, &[ty, id, v]),
                });
            }
            _ => out.push(i.clone()),
        }
    }
    for k in local_size_id {
        let i = out[k].clone();
        let dims: Option<Vec<u32>> = i[3..6].iter().map(|p| values.get(p).copied()).collect();
        let d = dims.ok_or("LocalSizeId operands are not constants")?;
        out[k] = make(OP_EXECUTION_MODE, &[i[1], MODE_LOCAL_SIZE, d[0], d[1], d[2]]);
    }
    // The folded workgroup size goes into the LocalSize execution mode, which naga reads.
    if let Some(wg) = wg_id {
        if let Some(parts) = composites.get(&wg) {
            let dims: Option<Vec<u32>> = parts.iter().map(|p| values.get(p).copied()).collect();
            if let Some(d) = dims {
                for i in out.iter_mut() {
                    if op(i) == OP_EXECUTION_MODE && i.len() >= 6 && i[2] == MODE_LOCAL_SIZE {
                        i[3..6].copy_from_slice(&d[..3]);
                    }
                }
            }
        }
    }
    let bound = header[3];
    Ok(Some(assemble(header, bound, &out)))
}

// ---------------------------------------------------------------------------------------
// Order of the module-scope declarations

/// Reorders the types, constants and global variables so that each comes after what it
/// uses (a stable topological order: the original order wherever it is already valid).
/// The passes add declarations and reuse existing ones; reusing a type that glslang
/// declared late (a pointer first needed by a later access chain) in an earlier function
/// type would otherwise leave a use before its definition. Deterministic.
pub fn order_globals(words: &[u32]) -> Vec<u32> {
    let Ok((header, insts)) = parse(words) else { return words.to_vec() };
    let end = insts.iter().position(|i| op(i) == 54).unwrap_or(insts.len()); // OpFunction
    let is_decl = |o: u32| (19..=39).contains(&o) || o == 322 || (41..=52).contains(&o) || o == 59 || o == 1;
    let Some(start) = insts[..end].iter().position(|i| is_decl(op(i))) else { return words.to_vec() };
    let section = &insts[start..end];
    let result = |i: &Inst| -> Option<u32> {
        let o = op(i);
        if (19..=39).contains(&o) || o == 322 {
            i.get(1).copied()
        } else if is_decl(o) {
            i.get(2).copied()
        } else {
            None
        }
    };
    let def: HashMap<u32, usize> = section.iter().enumerate().filter_map(|(k, i)| result(i).map(|r| (r, k))).collect();
    // 0: not placed, 1: being placed, 2: placed
    let mut state = vec![0u8; section.len()];
    let mut order: Vec<usize> = Vec::with_capacity(section.len());
    fn place(k: usize, section: &[Inst], def: &HashMap<u32, usize>, state: &mut [u8], order: &mut Vec<usize>) {
        if state[k] != 0 {
            return;
        }
        state[k] = 1;
        for w in uses_of(&section[k]) {
            if let Some(&d) = def.get(&w) {
                // a cycle (OpTypeForwardPointer) is left as it was
                if state[d] == 0 {
                    place(d, section, def, state, order);
                }
            }
        }
        state[k] = 2;
        order.push(k);
    }
    for k in 0..section.len() {
        place(k, section, &def, &mut state, &mut order);
    }
    if order.iter().enumerate().all(|(a, b)| a == *b) {
        return words.to_vec();
    }
    let mut out: Vec<Inst> = insts[..start].to_vec();
    out.extend(order.into_iter().map(|k| section[k].clone()));
    out.extend_from_slice(&insts[end..]);
    let bound = header[3];
    assemble(header, bound, &out)
}

/// The ids a module-scope declaration refers to (not its literals).
fn uses_of(i: &Inst) -> Vec<u32> {
    let w = |r: std::ops::RangeFrom<usize>| i.get(r).map(|s| s.to_vec()).unwrap_or_default();
    match op(i) {
        23 | 24 | 25 | 27 | 29 => w(2..).into_iter().take(1).collect(), // vector, matrix, image, sampled image, runtime array
        28 => w(2..).into_iter().take(2).collect(),                     // array: element, length
        30 | 33 => w(2..),                                              // struct, function
        32 => w(3..),                                                   // pointer: pointee
        41 | 42 | 43 | 45 | 46 | 48 | 49 | 50 | 1 => w(1..).into_iter().take(1).collect(),
        44 | 51 => [vec![i[1]], w(3..)].concat(),                       // composites
        52 => [vec![i[1]], w(4..)].concat(),                            // OpSpecConstantOp
        59 => [vec![i[1]], w(4..)].concat(),                            // variable, initializer
        _ => vec![],
    }
}
