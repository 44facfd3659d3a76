//! SPIR-V gap fills applied to naga's *input* only (the shipped SPIR-V stays glslang's).
//!
//! Contract
//! - `subpass_to_fetch` turns every input attachment (`subpassInput`, `isubpassInput`,
//!   `usubpassInput`, and the `MS` forms; `OpTypeImage` with `Dim SubpassData`) into a
//!   sampled 2D image at the same set/binding, and every `subpassLoad` (`OpImageRead` of
//!   one) into an `OpImageFetch` at `ivec2(gl_FragCoord.xy)` plus the load's offset, at
//!   level 0 (or the load's sample for `MS`). That is what an input attachment reads, so
//!   the fill is exact; naga 30's SPIR-V reader has no subpass data ("unsupported image
//!   dimension"). The engine binds the attachment's image as a sampled texture there.
//!   `gl_FragCoord` is added to the entry point's interface when the stage lacks it.
//! - `flatten_io_structs` replaces every stage input or output variable of a struct type
//!   (`in struct { ... } In;`, `out Block { ... } b;`; not the built-in `gl_PerVertex`)
//!   by one variable per member, at the member's location: its `Location` decoration if
//!   it has one, else the variable's location plus the member's index (each member of a
//!   32-bit scalar or vector takes one location). Interpolation decorations of the
//!   variable and of the member are kept. Access chains, loads and stores of the variable
//!   are rewritten to the members. naga 30 refuses struct-typed inputs ("Only numeric
//!   scalars and vectors are allowed") and silently drops struct-typed vertex outputs.
//!   A member or a use the pass does not handle (a matrix, an array or a struct member, a
//!   64-bit member, the variable passed to a function or copied) is an error naming it,
//!   never a wrong module.
//! - `exact_smod` writes every `OpSMod` (GLSL `%` on signed integers) as SPIR-V defines it,
//!   from `OpSRem`: naga 30 reads it through floats (inexact above 2^24) and refuses its own
//!   reading for vectors.
//! - `declare_coordinate_types` declares the `vec2` / `vec3` types naga's reader looks up
//!   for arrayed images' coordinates (it panics without them); it changes no program.
//! - `check_arrayed_size_queries` refuses, naming it, a size query of an arrayed texture whose
//!   layer count is read (naga 30 drops it).
//! The fills return `Ok(None)` when the module has nothing to fill, and are deterministic.

use std::collections::{BTreeMap, HashMap};

use crate::spirv_pass::{assemble, literal_string, make, op, parse, string_words, Inst};

const OP_NAME: u32 = 5;
const OP_MEMBER_NAME: u32 = 6;
const OP_ENTRY_POINT: u32 = 15;
const OP_TYPE_BOOL: u32 = 20;
const OP_TYPE_INT: u32 = 21;
const OP_TYPE_FLOAT: u32 = 22;
const OP_TYPE_VECTOR: u32 = 23;
const OP_TYPE_IMAGE: u32 = 25;
const OP_TYPE_STRUCT: u32 = 30;
const OP_TYPE_POINTER: u32 = 32;
const OP_TYPE_FUNCTION: u32 = 33;
const OP_CONSTANT: u32 = 43;
const OP_CONSTANT_COMPOSITE: u32 = 44;
const OP_CONSTANT_NULL: u32 = 46;
const OP_FUNCTION: u32 = 54;
const OP_FUNCTION_CALL: u32 = 57;
const OP_VARIABLE: u32 = 59;
const OP_LOAD: u32 = 61;
const OP_STORE: u32 = 62;
const OP_COPY_MEMORY: u32 = 63;
const OP_COPY_MEMORY_SIZED: u32 = 64;
const OP_ACCESS_CHAIN: u32 = 65;
const OP_IN_BOUNDS_ACCESS_CHAIN: u32 = 66;
const OP_PTR_ACCESS_CHAIN: u32 = 67;
const OP_DECORATE: u32 = 71;
const OP_MEMBER_DECORATE: u32 = 72;
const OP_VECTOR_SHUFFLE: u32 = 79;
const OP_COMPOSITE_CONSTRUCT: u32 = 80;
const OP_COMPOSITE_EXTRACT: u32 = 81;
const OP_COPY_OBJECT: u32 = 83;
const OP_IMAGE_FETCH: u32 = 95;
const OP_IMAGE_READ: u32 = 98;
const OP_CONVERT_F_TO_S: u32 = 110;
const OP_I_ADD: u32 = 128;
const DEC_BUILTIN: u32 = 11;
const DEC_LOCATION: u32 = 30;
const DEC_INPUT_ATTACHMENT_INDEX: u32 = 43;
const BUILTIN_FRAG_COORD: u32 = 15;
const SC_INPUT: u32 = 1;
const SC_OUTPUT: u32 = 3;
const DIM_2D: u32 = 1;
const DIM_SUBPASS: u32 = 6;
const IMAGE_OPERAND_LOD: u32 = 0x2;
/// Decorations of a variable or member that carry over to the flattened member variables.
const KEPT_DECORATIONS: [u32; 6] = [13, 14, 16, 17, 18, 31]; // NoPerspective Flat Centroid Sample Invariant Component

/// Index of the first word after an `OpEntryPoint`'s name string (its interface ids).
pub(crate) fn entry_interface_start(i: &Inst) -> usize {
    let mut k = 3;
    while k < i.len() {
        let w = i[k];
        k += 1;
        if w.to_le_bytes().contains(&0) {
            break;
        }
    }
    k
}

/// Existing ids of non-aggregate types (SPIR-V forbids declaring them twice), by key.
#[derive(Default)]
pub(crate) struct Types {
    by_key: HashMap<Vec<u32>, u32>,
    pub(crate) new: Vec<Inst>,
}

impl Types {
    pub(crate) fn scan(insts: &[Inst]) -> Types {
        let mut t = Types::default();
        for i in insts {
            if matches!(op(i), OP_TYPE_BOOL | OP_TYPE_INT | OP_TYPE_FLOAT | OP_TYPE_VECTOR | OP_TYPE_POINTER | OP_TYPE_FUNCTION) {
                let mut key = vec![op(i)];
                key.extend_from_slice(&i[2..]);
                t.by_key.entry(key).or_insert(i[1]);
            }
        }
        t
    }

    pub(crate) fn get(&mut self, bound: &mut u32, opcode: u32, operands: &[u32]) -> u32 {
        let mut key = vec![opcode];
        key.extend_from_slice(operands);
        if let Some(id) = self.by_key.get(&key) {
            return *id;
        }
        let id = *bound;
        *bound += 1;
        let mut ops = vec![id];
        ops.extend_from_slice(operands);
        self.new.push(make(opcode, &ops));
        self.by_key.insert(key, id);
        id
    }
}

/// The end of the module-scope section (new types, constants and variables go there,
/// after every definition they may use).
pub(crate) fn globals_end(insts: &[Inst]) -> usize {
    insts.iter().position(|i| op(i) == OP_FUNCTION).unwrap_or(insts.len())
}

fn last_of(insts: &[Inst], ops: &[u32]) -> Option<usize> {
    insts.iter().rposition(|i| ops.contains(&op(i))).map(|p| p + 1)
}

/// `subpassInput` -> sampled 2D image read with `OpImageFetch` at the fragment position.
pub fn subpass_to_fetch(words: &[u32]) -> Result<Option<Vec<u32>>, String> {
    let Ok((header, mut insts)) = parse(words) else { return Ok(None) };
    let subpass: Vec<u32> = insts
        .iter()
        .filter(|i| op(i) == OP_TYPE_IMAGE && i.len() >= 9 && i[3] == DIM_SUBPASS)
        .map(|i| i[1])
        .collect();
    if subpass.is_empty() {
        return Ok(None);
    }
    let mut bound = header[3];
    let mut types = Types::scan(&insts);
    let mut consts: HashMap<u32, u32> = HashMap::new();
    let mut zero_composites: Vec<u32> = Vec::new();
    let mut frag_coord = None;
    for i in &insts {
        match op(i) {
            OP_CONSTANT if i.len() == 4 => {
                consts.insert(i[2], i[3]);
            }
            OP_CONSTANT_COMPOSITE if i[3..].iter().all(|c| consts.get(c) == Some(&0)) => zero_composites.push(i[2]),
            OP_CONSTANT_NULL => zero_composites.push(i[2]),
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_BUILTIN && i[3] == BUILTIN_FRAG_COORD => frag_coord = Some(i[1]),
            _ => {}
        }
    }
    let f32_t = types.get(&mut bound, OP_TYPE_FLOAT, &[32]);
    let i32_t = types.get(&mut bound, OP_TYPE_INT, &[32, 1]);
    let v2f = types.get(&mut bound, OP_TYPE_VECTOR, &[f32_t, 2]);
    let v4f = types.get(&mut bound, OP_TYPE_VECTOR, &[f32_t, 4]);
    let v2i = types.get(&mut bound, OP_TYPE_VECTOR, &[i32_t, 2]);
    let p_in_v4f = types.get(&mut bound, OP_TYPE_POINTER, &[SC_INPUT, v4f]);
    let mut globals = std::mem::take(&mut types.new);
    let zero = bound;
    bound += 1;
    globals.push(make(OP_CONSTANT, &[i32_t, zero, 0]));
    let mut decorations = Vec::new();
    let fc = match frag_coord {
        Some(v) => v,
        None => {
            let v = bound;
            bound += 1;
            globals.push(make(OP_VARIABLE, &[p_in_v4f, v, SC_INPUT]));
            decorations.push(make(OP_DECORATE, &[v, DEC_BUILTIN, BUILTIN_FRAG_COORD]));
            for i in insts.iter_mut().filter(|i| op(i) == OP_ENTRY_POINT) {
                i.push(v);
                i[0] = ((i.len() as u32) << 16) | OP_ENTRY_POINT;
            }
            v
        }
    };
    let mut loaded: Vec<u32> = Vec::new();
    let mut out: Vec<Inst> = Vec::with_capacity(insts.len() + 16);
    for i in insts {
        match op(&i) {
            OP_TYPE_IMAGE if subpass.contains(&i[1]) => {
                let mut t = i.clone();
                t[3] = DIM_2D;
                t[7] = 1; // sampled
                out.push(t);
            }
            OP_DECORATE if i.len() >= 3 && i[2] == DEC_INPUT_ATTACHMENT_INDEX => {}
            OP_LOAD if subpass.contains(&i[1]) => {
                loaded.push(i[2]);
                out.push(i);
            }
            OP_IMAGE_READ if loaded.contains(&i[3]) => {
                let (ty, res, img, coord) = (i[1], i[2], i[3], i[4]);
                let (l, xy, ixy) = (bound, bound + 1, bound + 2);
                bound += 3;
                out.push(make(OP_LOAD, &[v4f, l, fc]));
                out.push(make(OP_VECTOR_SHUFFLE, &[v2f, xy, l, l, 0, 1]));
                out.push(make(OP_CONVERT_F_TO_S, &[v2i, ixy, xy]));
                let at = if zero_composites.contains(&coord) {
                    ixy
                } else {
                    let a = bound;
                    bound += 1;
                    out.push(make(OP_I_ADD, &[v2i, a, ixy, coord]));
                    a
                };
                let mut f = vec![ty, res, img, at];
                if i.len() > 5 {
                    f.extend_from_slice(&i[5..]); // Sample (MS); no level there
                } else {
                    f.extend_from_slice(&[IMAGE_OPERAND_LOD, zero]);
                }
                out.push(make(OP_IMAGE_FETCH, &f));
            }
            _ => out.push(i),
        }
    }
    let at = globals_end(&out);
    out.splice(at..at, globals);
    let d = last_of(&out, &[OP_DECORATE, OP_MEMBER_DECORATE]).ok_or("no decorations")?;
    out.splice(d..d, decorations);
    Ok(Some(assemble(header, bound, &out)))
}

struct Flat {
    members: Vec<(u32, u32)>, // (member variable id, member type)
    struct_ty: u32,
}

/// Struct-typed stage inputs/outputs -> one variable per member.
pub fn flatten_io_structs(words: &[u32]) -> Result<Option<Vec<u32>>, String> {
    let Ok((header, insts)) = parse(words) else { return Ok(None) };
    let mut names: HashMap<u32, String> = HashMap::new();
    let mut member_names: HashMap<(u32, u32), String> = HashMap::new();
    let mut decor: HashMap<u32, Vec<Inst>> = HashMap::new();
    let mut member_decor: HashMap<(u32, u32), Vec<Inst>> = HashMap::new();
    let mut structs: HashMap<u32, Vec<u32>> = HashMap::new();
    let mut pointers: HashMap<u32, (u32, u32)> = HashMap::new();
    let mut scalar_bits: HashMap<u32, u32> = HashMap::new(); // scalar/vector type -> component width
    let mut consts: HashMap<u32, u32> = HashMap::new();
    for i in &insts {
        match op(i) {
            OP_NAME => {
                names.insert(i[1], literal_string(&i[2..]));
            }
            OP_MEMBER_NAME => {
                member_names.insert((i[1], i[2]), literal_string(&i[3..]));
            }
            OP_DECORATE => decor.entry(i[1]).or_default().push(i.clone()),
            OP_MEMBER_DECORATE => member_decor.entry((i[1], i[2])).or_default().push(i.clone()),
            OP_TYPE_STRUCT => {
                structs.insert(i[1], i[2..].to_vec());
            }
            OP_TYPE_POINTER => {
                pointers.insert(i[1], (i[2], i[3]));
            }
            OP_TYPE_INT | OP_TYPE_FLOAT => {
                scalar_bits.insert(i[1], i[2]);
            }
            OP_TYPE_VECTOR => {
                if let Some(b) = scalar_bits.get(&i[2]).copied() {
                    scalar_bits.insert(i[1], b);
                }
            }
            OP_CONSTANT if i.len() == 4 => {
                consts.insert(i[2], i[3]);
            }
            _ => {}
        }
    }
    let has = |list: Option<&Vec<Inst>>, d: u32| list.map(|l| l.iter().any(|x| x[2 + usize::from(op(x) == OP_MEMBER_DECORATE)] == d)).unwrap_or(false);
    // the struct-typed interface variables to flatten, in module order
    let mut todo: BTreeMap<usize, (u32, u32, u32)> = BTreeMap::new(); // position -> (var, storage class, struct)
    for (k, i) in insts.iter().enumerate() {
        if op(i) != OP_VARIABLE || !(i[3] == SC_INPUT || i[3] == SC_OUTPUT) {
            continue;
        }
        let Some(&(_, pointee)) = pointers.get(&i[1]) else { continue };
        let Some(members) = structs.get(&pointee) else { continue };
        let builtin = has(decor.get(&i[2]), DEC_BUILTIN)
            || (0..members.len() as u32).any(|m| has(member_decor.get(&(pointee, m)), DEC_BUILTIN));
        if !builtin {
            todo.insert(k, (i[2], i[3], pointee));
        }
    }
    if todo.is_empty() {
        return Ok(None);
    }
    let mut bound = header[3];
    let mut types = Types::scan(&insts);
    let mut flats: HashMap<u32, Flat> = HashMap::new();
    let mut globals: Vec<Inst> = Vec::new();
    let mut new_names = Vec::new();
    let mut new_decor = Vec::new();
    for (&k, &(var, sc, st)) in &todo {
        let vname = names.get(&var).cloned().unwrap_or_else(|| format!("_{var}"));
        let base = decor.get(&var).and_then(|l| l.iter().find(|d| d[2] == DEC_LOCATION)).map(|d| d[3]);
        let mut members = Vec::new();
        let mut here = Vec::new();
        for (m, &mt) in structs[&st].iter().enumerate() {
            let mname = member_names.get(&(st, m as u32)).cloned().unwrap_or_else(|| format!("m{m}"));
            if scalar_bits.get(&mt) != Some(&32) {
                return Err(format!(
                    "stage {} '{vname}': member '{mname}' is not a 32-bit scalar or vector (matrices, arrays, structs and 64-bit members are not flattened)",
                    if sc == SC_INPUT { "input" } else { "output" }
                ));
            }
            let md = member_decor.get(&(st, m as u32));
            let loc = md
                .and_then(|l| l.iter().find(|d| d[3] == DEC_LOCATION))
                .map(|d| d[4])
                .or(base.map(|b| b + m as u32))
                .ok_or_else(|| format!("stage interface struct '{vname}' has no location"))?;
            let ptr = types.get(&mut bound, OP_TYPE_POINTER, &[sc, mt]);
            here.append(&mut types.new);
            let v = bound;
            bound += 1;
            here.push(make(OP_VARIABLE, &[ptr, v, sc]));
            let mut nm = vec![v];
            nm.extend(string_words(&format!("{vname}_{mname}")));
            new_names.push(make(OP_NAME, &nm));
            new_decor.push(make(OP_DECORATE, &[v, DEC_LOCATION, loc]));
            let mut kept: Vec<u32> = Vec::new();
            for d in decor.get(&var).into_iter().flatten() {
                if KEPT_DECORATIONS.contains(&d[2]) && !kept.contains(&d[2]) {
                    kept.push(d[2]);
                    new_decor.push(make(OP_DECORATE, &[&[v][..], &d[2..]].concat()));
                }
            }
            for d in md.into_iter().flatten() {
                if KEPT_DECORATIONS.contains(&d[3]) && !kept.contains(&d[3]) {
                    kept.push(d[3]);
                    new_decor.push(make(OP_DECORATE, &[&[v][..], &d[3..]].concat()));
                }
            }
            members.push((v, mt));
        }
        let _ = k;
        globals.append(&mut here);
        flats.insert(var, Flat { members, struct_ty: st });
    }
    let mut out: Vec<Inst> = Vec::with_capacity(insts.len() + 32);
    for i in insts {
        let o = op(&i);
        match o {
            // the member variables (at the end of the globals) replace the struct variable
            OP_VARIABLE if flats.contains_key(&i[2]) => {}
            OP_NAME | OP_DECORATE if flats.contains_key(&i[1]) => {}
            OP_ENTRY_POINT => {
                let s = entry_interface_start(&i);
                let mut ops = i[1..s].to_vec();
                for id in &i[s..] {
                    match flats.get(id) {
                        Some(f) => ops.extend(f.members.iter().map(|(v, _)| *v)),
                        None => ops.push(*id),
                    }
                }
                out.push(make(OP_ENTRY_POINT, &ops));
            }
            OP_ACCESS_CHAIN | OP_IN_BOUNDS_ACCESS_CHAIN if flats.contains_key(&i[3]) => {
                let f = &flats[&i[3]];
                let idx = i.get(4).and_then(|c| consts.get(c)).copied().ok_or("an access chain into a stage interface struct without a constant member index")?;
                let (mv, _) = *f.members.get(idx as usize).ok_or("member index out of range")?;
                let mut ops = vec![i[1], i[2], mv];
                ops.extend_from_slice(&i[5..]);
                out.push(make(o, &ops));
            }
            OP_LOAD if flats.contains_key(&i[3]) => {
                let f = &flats[&i[3]];
                let mut parts = Vec::new();
                for (mv, mt) in &f.members {
                    let r = bound;
                    bound += 1;
                    out.push(make(OP_LOAD, &[*mt, r, *mv]));
                    parts.push(r);
                }
                let mut ops = vec![f.struct_ty, i[2]];
                ops.extend(parts);
                out.push(make(OP_COMPOSITE_CONSTRUCT, &ops));
            }
            OP_STORE if flats.contains_key(&i[1]) => {
                let f = &flats[&i[1]];
                for (m, (mv, mt)) in f.members.iter().enumerate() {
                    let r = bound;
                    bound += 1;
                    out.push(make(OP_COMPOSITE_EXTRACT, &[*mt, r, i[2], m as u32]));
                    out.push(make(OP_STORE, &[*mv, r]));
                }
            }
            OP_FUNCTION_CALL | OP_COPY_MEMORY | OP_COPY_MEMORY_SIZED | OP_COPY_OBJECT | OP_PTR_ACCESS_CHAIN => {
                let operands: &[u32] = match o {
                    OP_FUNCTION_CALL => &i[4..],
                    OP_COPY_MEMORY | OP_COPY_MEMORY_SIZED => &i[1..3],
                    _ => &i[3..4],
                };
                if let Some(v) = operands.iter().find(|w| flats.contains_key(w)) {
                    return Err(format!(
                        "stage interface struct '{}' is passed to a function or copied as a whole (not flattened by toonflect)",
                        names.get(v).cloned().unwrap_or_default()
                    ));
                }
                out.push(i);
            }
            _ => out.push(i),
        }
    }
    let g = globals_end(&out);
    out.splice(g..g, globals);
    let d = last_of(&out, &[OP_DECORATE, OP_MEMBER_DECORATE]).ok_or("no decorations")?;
    out.splice(d..d, new_decor);
    let n = last_of(&out, &[OP_NAME, OP_MEMBER_NAME]).unwrap_or(d);
    out.splice(n..n, new_names);
    Ok(Some(assemble(header, bound, &out)))
}

const OP_EXT_INST_: u32 = 12;
const OP_IMAGE_: u32 = 100;
const OP_IMAGE_QUERY_SIZE_LOD: u32 = 103;
const OP_IMAGE_QUERY_SIZE: u32 = 104;
const OP_S_NEGATE: u32 = 126;
const OP_S_REM: u32 = 138;
const OP_S_MOD: u32 = 139;
const OP_SHIFT_RIGHT_ARITHMETIC: u32 = 195;
const OP_BITWISE_OR: u32 = 197;
const OP_BITWISE_XOR: u32 = 198;
const OP_BITWISE_AND: u32 = 199;

/// `OpSMod` -> its exact integer form. naga 30 reads `OpSMod` as
/// `x - y * int(floor(float(x) / float(y)))`, wrong for |x| > 2^24 and refused by its own
/// validator for vectors (it casts to a float of the vector's byte size: "Operation Multiply
/// can't work with ... width: 8"). The fill is SPIR-V's definition (the remainder takes the
/// divisor's sign) in integer operations only, no select (GLSL ES 3.00 has no integer `mix`):
/// `r = x srem y; m = ((r ^ y) >> 31) & ((r | -r) >> 31); r + (y & m)` (arithmetic shifts:
/// `m` is all ones when r != 0 and r, y differ in sign). 32-bit operands only.
pub fn exact_smod(words: &[u32]) -> Result<Option<Vec<u32>>, String> {
    let Ok((header, insts)) = parse(words) else { return Ok(None) };
    if !insts.iter().any(|i| op(i) == OP_S_MOD) {
        return Ok(None);
    }
    let mut bound = header[3];
    let mut int_width: HashMap<u32, u32> = HashMap::new();
    let mut vectors: HashMap<u32, (u32, u32)> = HashMap::new(); // vector -> (component, size)
    let mut int31: HashMap<u32, u32> = HashMap::new();           // int type -> OpConstant 31
    for i in &insts {
        match op(i) {
            OP_TYPE_INT => {
                int_width.insert(i[1], i[2]);
            }
            OP_TYPE_VECTOR => {
                vectors.insert(i[1], (i[2], i[3]));
            }
            OP_CONSTANT if i.len() == 4 && i[3] == 31 => {
                int31.entry(i[1]).or_insert(i[2]);
            }
            _ => {}
        }
    }
    let mut new_consts: Vec<Inst> = Vec::new();
    let mut shift: HashMap<u32, u32> = HashMap::new();   // operand type -> constant 31 of it
    let mut body = Vec::with_capacity(insts.len() + 16);
    let end = globals_end(&insts);
    let mut fresh = || {
        bound += 1;
        bound - 1
    };
    for i in &insts[end..] {
        let (comp, n) = if op(i) == OP_S_MOD { vectors.get(&i[1]).copied().unwrap_or((i[1], 1)) } else { (0, 0) };
        if op(i) != OP_S_MOD || int_width.get(&comp) != Some(&32) {
            body.push(i.clone());
            continue;
        }
        let (ty, res, x, y) = (i[1], i[2], i[3], i[4]);
        let k = match shift.get(&ty) {
            Some(k) => *k,
            None => {
                let s = match int31.get(&comp) {
                    Some(c) => *c,
                    None => {
                        let c = fresh();
                        new_consts.push(make(OP_CONSTANT, &[comp, c, 31]));
                        int31.insert(comp, c);
                        c
                    }
                };
                let k = if n == 1 {
                    s
                } else {
                    let v = fresh();
                    let mut cc = vec![ty, v];
                    cc.extend(std::iter::repeat(s).take(n as usize));
                    new_consts.push(make(OP_CONSTANT_COMPOSITE, &cc));
                    v
                };
                shift.insert(ty, k);
                k
            }
        };
        let (r, xr, sign, neg, or, nz, m, ym) = (fresh(), fresh(), fresh(), fresh(), fresh(), fresh(), fresh(), fresh());
        body.push(make(OP_S_REM, &[ty, r, x, y]));
        body.push(make(OP_BITWISE_XOR, &[ty, xr, r, y]));
        body.push(make(OP_SHIFT_RIGHT_ARITHMETIC, &[ty, sign, xr, k]));
        body.push(make(OP_S_NEGATE, &[ty, neg, r]));
        body.push(make(OP_BITWISE_OR, &[ty, or, r, neg]));
        body.push(make(OP_SHIFT_RIGHT_ARITHMETIC, &[ty, nz, or, k]));
        body.push(make(OP_BITWISE_AND, &[ty, m, sign, nz]));
        body.push(make(OP_BITWISE_AND, &[ty, ym, y, m]));
        body.push(make(OP_I_ADD, &[ty, res, r, ym]));
    }
    if body.len() == insts.len() - end {
        return Ok(None);     // only non-32-bit ones: left to naga
    }
    let mut out: Vec<Inst> = insts[..end].to_vec();
    out.extend(new_consts);
    out.extend(body);
    Ok(Some(assemble(header, bound, &out)))
}

/// The vector types naga 30's reader needs for arrayed images: splitting the layer off an
/// arrayed image's coordinate it looks up `vec2` / `vec3` of the coordinate's scalar kind,
/// and panics ("Required coordinate type should have been set up by `parse_type_image`!")
/// when the module never declared it (`texelFetch` of a `sampler2DArray` in a stage with no
/// `ivec2`). Declares the missing ones (unused types change no program); not a gap fill.
pub fn declare_coordinate_types(words: &[u32]) -> Result<Option<Vec<u32>>, String> {
    let Ok((header, insts)) = parse(words) else { return Ok(None) };
    let mut sizes: Vec<u32> = insts
        .iter()
        .filter(|i| op(i) == OP_TYPE_IMAGE && i.len() > 5 && i[5] == 1)
        .filter_map(|i| match i[3] {
            0 => None,             // 1D: a scalar coordinate
            1 => Some(2),          // 2D
            _ => Some(3),          // 3D, cube
        })
        .collect();
    sizes.sort();
    sizes.dedup();
    if sizes.is_empty() {
        return Ok(None);
    }
    let scalars: Vec<u32> = insts
        .iter()
        .filter(|i| matches!(op(i), OP_TYPE_INT | OP_TYPE_FLOAT) && i[2] == 32)
        .map(|i| i[1])
        .collect();
    let mut bound = header[3];
    let mut types = Types::scan(&insts);
    for s in &scalars {
        for n in &sizes {
            types.get(&mut bound, OP_TYPE_VECTOR, &[*s, *n]);
        }
    }
    if types.new.is_empty() {
        return Ok(None);
    }
    let end = globals_end(&insts);
    let mut out: Vec<Inst> = insts[..end].to_vec();
    out.extend(std::mem::take(&mut types.new));
    out.extend_from_slice(&insts[end..]);
    Ok(Some(assemble(header, bound, &out)))
}

/// Refuses, naming it, what naga 30's reader gets wrong about size queries: for an arrayed
/// image (`sampler2DArray`, `samplerCubeArray`, `image2DArray`) `OpImageQuerySize[Lod]`
/// returns width, height and the layer count, and naga reads only width and height ("TODO:
/// handle arrays and cubes" in its reader). Reading `.x` or `.y` of the result is right, so
/// only a use of the layer count or of the whole vector is refused.
pub fn check_arrayed_size_queries(words: &[u32]) -> Result<(), String> {
    let Ok((_, insts)) = parse(words) else { return Ok(()) };
    let arrayed: std::collections::HashSet<u32> = insts
        .iter()
        .filter(|i| op(i) == OP_TYPE_IMAGE && i.len() > 5 && i[5] == 1)
        .map(|i| i[1])
        .collect();
    if arrayed.is_empty() {
        return Ok(());
    }
    let mut value_type: HashMap<u32, u32> = HashMap::new();
    let mut queries: Vec<u32> = Vec::new();
    for i in &insts {
        if i.len() >= 3 && matches!(op(i), OP_LOAD | OP_IMAGE_ | OP_COPY_OBJECT) {
            value_type.insert(i[2], i[1]);
        }
        if matches!(op(i), OP_IMAGE_QUERY_SIZE_LOD | OP_IMAGE_QUERY_SIZE)
            && value_type.get(&i[3]).is_some_and(|t| arrayed.contains(t))
        {
            queries.push(i[2]);
        }
    }
    let body = &insts[globals_end(&insts)..];
    for q in queries {
        for i in body {
            let ok = match op(i) {
                OP_IMAGE_QUERY_SIZE_LOD | OP_IMAGE_QUERY_SIZE if i[2] == q => true, // itself
                8 | 246 | 247 | 250 | 251 => true,                                 // literals
                OP_EXT_INST_ => !i.iter().skip(5).any(|w| *w == q),
                OP_COMPOSITE_EXTRACT if i[3] == q => i.len() == 5 && i[4] < 2,
                OP_VECTOR_SHUFFLE if i[3] == q || i[4] == q => {
                    // components of the query: 0..3 if it is the first vector, else 3..6
                    let base = if i[3] == q { 0 } else { 3 };
                    i[5..].iter().all(|c| *c == u32::MAX || !(base + 2..base + 3).contains(c))
                }
                _ => !i.iter().skip(1).any(|w| *w == q),
            };
            if !ok {
                return Err("textureSize / imageSize of an arrayed texture used for its layer count (.z) or whole: naga 30's SPIR-V reader drops the layer count (only .x and .y are read right)".into());
            }
        }
    }
    Ok(())
}
