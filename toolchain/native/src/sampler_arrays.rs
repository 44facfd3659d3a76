//! Arrays of textures and samplers for naga's targets: one variable per element.
//!
//! Contract
//! - `scalarize` replaces every `UniformConstant` array of constant size of combined image
//!   samplers, sampled or storage images, or samplers (`uniform sampler2D shadowMaps[4]`)
//!   by one variable per element, named `<name>_<k>`: element 0 keeps the array's set and
//!   binding, and element k >= 1 takes the next free binding after the highest one the
//!   module uses in that set (arrays in order of set and binding, then elements in order).
//!   WebGPU has no binding arrays and naga 30's GLSL writer has none; with one variable per
//!   element every target expresses the program. It runs before `split_combined`, which
//!   then splits each element like any combined sampler.
//! - A constant index (`shadowMaps[2]`) reads that element's variable. A dynamic index
//!   (`shadowMaps[cascade]`, a loop counter) turns the instruction that uses the element
//!   (a sample, fetch, gather, size query, image load or store, or a call that takes the
//!   element) into a call of a generated function that switches on the index, does the
//!   instruction on each element and returns its result through an `OpPhi`. That is exact
//!   for every index in range; an index out of range reads element 0 (undefined in Vulkan).
//!   A sample with implicit derivatives switches only when its index is loaded straight
//!   from a uniform or push constant block (provably uniform for WGSL); with any other
//!   index it is done on every element and the result `OpSelect`ed, where it stands (exact,
//!   N samples instead of one). A size query in a generated function asks for the unsigned
//!   size and bitcasts it (naga types every size query u32), and for an arrayed texture
//!   returns width and height only (naga reads no more: check_arrayed_size_queries lets
//!   nothing else be used).
//! - A use the pass does not handle (an array of arrays, the whole array loaded, copied or
//!   passed to a function, two dynamically indexed arrays in one instruction, a 64-bit
//!   index) is an error naming it, never a wrong module. Returns `Ok(None)` when the module
//!   has no such array. Deterministic: the same words give the same words.

use std::collections::{BTreeSet, HashMap, HashSet};

use serde_json::{json, Value};

use crate::spirv_fill::{entry_interface_start, globals_end, Types};
use crate::spirv_pass::{assemble, literal_string, make, op, parse, string_words, Inst};

const OP_STRING: u32 = 7;
const OP_LINE: u32 = 8;
const OP_EXT_INST_IMPORT: u32 = 11;
const OP_EXT_INST: u32 = 12;
const OP_ENTRY_POINT: u32 = 15;
const OP_NAME: u32 = 5;
const OP_TYPE_VOID: u32 = 19;
const OP_TYPE_BOOL: u32 = 20;
const OP_TYPE_INT: u32 = 21;
const OP_TYPE_VECTOR: u32 = 23;
const OP_TYPE_IMAGE: u32 = 25;
const OP_TYPE_SAMPLER: u32 = 26;
const OP_TYPE_SAMPLED_IMAGE: u32 = 27;
const OP_TYPE_ARRAY: u32 = 28;
const OP_TYPE_POINTER: u32 = 32;
const OP_TYPE_FUNCTION: u32 = 33;
const OP_CONSTANT: u32 = 43;
const OP_FUNCTION: u32 = 54;
const OP_FUNCTION_PARAMETER: u32 = 55;
const OP_FUNCTION_END: u32 = 56;
const OP_FUNCTION_CALL: u32 = 57;
const OP_VARIABLE: u32 = 59;
const OP_LOAD: u32 = 61;
const OP_IMAGE_TEXEL_POINTER: u32 = 60;
const OP_ACCESS_CHAIN: u32 = 65;
const OP_IN_BOUNDS_ACCESS_CHAIN: u32 = 66;
const OP_DECORATE: u32 = 71;
const OP_DECORATION_GROUP: u32 = 73;
const OP_VECTOR_SHUFFLE: u32 = 79;
const OP_COMPOSITE_CONSTRUCT: u32 = 80;
const OP_COPY_OBJECT: u32 = 83;
const OP_BITCAST: u32 = 124;
const OP_SAMPLED_IMAGE: u32 = 86;
const OP_IMAGE: u32 = 100;
const OP_I_EQUAL: u32 = 170;
const OP_SELECT: u32 = 169;
const OP_PHI: u32 = 245;
const OP_SELECTION_MERGE: u32 = 247;
const OP_LABEL: u32 = 248;
const OP_BRANCH: u32 = 249;
const OP_SWITCH: u32 = 251;
const OP_RETURN: u32 = 253;
const OP_RETURN_VALUE: u32 = 254;
const DEC_BINDING: u32 = 33;
const DEC_DESCRIPTOR_SET: u32 = 34;
const SC_UNIFORM_CONSTANT: u32 = 0;
const SC_UNIFORM: u32 = 2;
const SC_PUSH_CONSTANT: u32 = 9;

/// Body opcodes without a result id (the rest put theirs in word 2).
const NO_RESULT: [u32; 22] = [
    8, 317, 62, 63, 64, 99, 218, 219, 224, 225, 246, 247, 248, 249, 250, 251, 252, 253, 254, 255, 4416, 56,
];
/// Body opcodes whose operands hold literals that may equal an id (not scanned for stray uses).
const LITERAL_OPERANDS: [u32; 5] = [OP_LINE, 246, OP_SELECTION_MERGE, 250, OP_SWITCH];

/// (has a result, index of the ImageOperands mask word) of the image instructions that may
/// take an element; `usize::MAX`: no mask.
fn image_op(o: u32) -> Option<(bool, usize)> {
    Some(match o {
        87 | 88 | 91 | 92 | 95 | 98 => (true, 5),
        89 | 90 | 93 | 94 | 96 | 97 => (true, 6),
        99 => (false, 4),
        103..=107 => (true, usize::MAX),
        _ => return None,
    })
}

/// Image instructions with implicit derivatives: unless the index is loaded straight from a
/// uniform or push constant block, done on every element and the result selected
/// (`OpSelect`), so they stay in the control flow the source had them in (WGSL requires
/// uniform control flow for them, and tint cannot prove other indices uniform).
const IMPLICIT_LOD: [u32; 5] = [87, 89, 91, 93, 105];

/// One array made into per-element variables (for the manifest).
pub struct ArrayInfo {
    pub name: String,
    pub set: u32,
    pub binding: u32,
    pub kind: &'static str,
    /// (element variable name, binding), element 0 first.
    pub elements: Vec<(String, u32)>,
}

impl ArrayInfo {
    pub fn json(&self) -> Value {
        json!({"name": self.name, "set": self.set, "binding": self.binding, "kind": self.kind,
               "size": self.elements.len(),
               "elements": self.elements.iter().map(|(n, b)| json!({"name": n, "binding": b})).collect::<Vec<_>>()})
    }
}

struct Array {
    vars: Vec<u32>,
    name: String,
}

/// A value (or pointer) that depends on a dynamically indexed element: the array, the
/// index, and the instructions from the element's load on that made it.
#[derive(Clone)]
struct Dyn {
    array: u32,
    index: u32,
    chain: Vec<Inst>,
}

/// One case of a generated function: the ids it has made for the original ones.
struct Case<'a> {
    local: &'a mut HashMap<u32, u32>,
    sources: &'a HashMap<u32, Source>,
    pids: &'a [u32],
    defs: &'a HashMap<u32, Inst>,
    f: &'a mut Vec<Inst>,
    bound: &'a mut u32,
}

impl Case<'_> {
    fn fresh(&mut self) -> u32 {
        *self.bound += 1;
        *self.bound - 1
    }

    /// The id this case uses for the original operand `w`.
    fn resolve(&mut self, w: u32) -> u32 {
        if let Some(v) = self.local.get(&w) {
            return *v;
        }
        match self.sources[&w] {
            Source::Keep => w,
            Source::Param(i) => self.pids[i],
            Source::Reload(id) => {
                let mut l = self.defs[&id].clone();
                l[2] = self.fresh();
                self.local.insert(id, l[2]);
                self.f.push(l.clone());
                l[2]
            }
        }
    }
}

/// How a generated function gets an operand of the instruction it repeats.
#[derive(Clone, Copy)]
enum Source {
    Keep,            // a module-scope id
    Param(usize),    // passed in (its position among the parameters after the index)
    Reload(u32),     // a load of a UniformConstant variable: done again in each case
}

struct Pass {
    bound: u32,
    types: Types,
    void: u32,
    int_width: HashMap<u32, u32>,
    signed_int: HashSet<u32>,
    vector_size: HashMap<u32, u32>,
    vector_of: HashMap<u32, u32>,     // vector type -> component type
    arrayed: HashSet<u32>,            // arrayed image types
    globals: HashSet<u32>,
    uniform_constant_vars: HashSet<u32>,
    storage_class: HashMap<u32, u32>,
    value_type: HashMap<u32, u32>,
    arrays: HashMap<u32, Array>,
    constants: HashMap<(u32, u32), u32>,
    helpers: Vec<Inst>,
    helper_names: Vec<Inst>,
}

impl Pass {
    fn fresh(&mut self) -> u32 {
        self.bound += 1;
        self.bound - 1
    }

    /// Whether `index` is loaded straight from a uniform buffer or push constant block (or
    /// is a specialization constant): uniform for WGSL's analysis, so a switch may sample.
    fn uniform_index(&self, index: u32, defs: &HashMap<u32, Inst>) -> bool {
        if self.globals.contains(&index) {
            return true;
        }
        let Some(load) = defs.get(&index).filter(|d| op(d) == OP_LOAD) else { return false };
        let base = match defs.get(&load[3]) {
            Some(ac) if matches!(op(ac), OP_ACCESS_CHAIN | OP_IN_BOUNDS_ACCESS_CHAIN) => {
                // every index of the chain a constant, so the address is uniform too
                if !ac[4..].iter().all(|w| self.globals.contains(w)) {
                    return false;
                }
                ac[3]
            }
            Some(_) => return false,
            None => load[3],
        };
        matches!(self.storage_class.get(&base), Some(&(SC_UNIFORM | SC_PUSH_CONSTANT)))
    }

    /// The unsigned 32-bit type of the shape of `ty` when `ty` is a signed 32-bit integer
    /// scalar or vector.
    fn unsigned_of(&mut self, ty: u32) -> Option<u32> {
        let comp = self.vector_of.get(&ty).copied().unwrap_or(ty);
        if !self.signed_int.contains(&comp) || self.int_width.get(&comp) != Some(&32) {
            return None;
        }
        let u = self.types.get(&mut self.bound, OP_TYPE_INT, &[32, 0]);
        Some(match self.vector_size.get(&ty) {
            Some(&n) => self.types.get(&mut self.bound, OP_TYPE_VECTOR, &[u, n]),
            None => u,
        })
    }

    /// An OpConstant of integer type `ty` with value `v` (an existing one, else a new one).
    fn constant(&mut self, ty: u32, v: u32) -> u32 {
        if let Some(c) = self.constants.get(&(ty, v)) {
            return *c;
        }
        let id = self.fresh();
        self.types.new.push(make(OP_CONSTANT, &[ty, id, v]));
        self.constants.insert((ty, v), id);
        id
    }

    /// `u` (an implicit-derivative image instruction on the dynamic element `d`) done on
    /// every element where it stands, then `OpSelect`ed by the index; appended to `out`.
    fn select_all(&mut self, u: &Inst, d: &Dyn, out: &mut Vec<Inst>) -> Result<(), String> {
        let idx_ty = self.index_type(d, &HashMap::new(), out)?;
        let boolean = self.types.get(&mut self.bound, OP_TYPE_BOOL, &[]);
        let vars = self.arrays[&d.array].vars.clone();
        let mut result = 0;
        for (k, var) in vars.iter().enumerate() {
            let mut local: HashMap<u32, u32> = HashMap::new();
            for (ci, c) in d.chain.iter().enumerate() {
                let mut c2 = c.clone();
                if ci == 0 {
                    c2[3] = *var;
                } else {
                    for w in c2.iter_mut().skip(3) {
                        *w = *local.get(w).unwrap_or(w);
                    }
                }
                c2[2] = self.fresh();
                local.insert(c[2], c2[2]);
                out.push(c2);
            }
            let mut u2 = u.clone();
            u2[3] = local[&u[3]];
            u2[2] = self.fresh();
            out.push(u2.clone());
            if k == 0 {
                result = u2[2];
                continue;
            }
            let kc = self.constant(idx_ty, k as u32);
            let mut eq = self.fresh();
            out.push(make(OP_I_EQUAL, &[boolean, eq, d.index, kc]));
            if let Some(&n) = self.vector_size.get(&u[1]) {
                // SPIR-V 1.0 selects vectors by a vector of booleans
                let bvec = self.types.get(&mut self.bound, OP_TYPE_VECTOR, &[boolean, n]);
                let v = self.fresh();
                let mut cc = vec![bvec, v];
                cc.extend(std::iter::repeat(eq).take(n as usize));
                out.push(make(OP_COMPOSITE_CONSTRUCT, &cc));
                eq = v;
            }
            let r = if k + 1 == vars.len() { u[2] } else { self.fresh() };
            out.push(make(OP_SELECT, &[u[1], r, eq, u2[2], result]));
            result = r;
        }
        if vars.len() == 1 {
            out.push(make(OP_COPY_OBJECT, &[u[1], u[2], result]));
        }
        Ok(())
    }

    /// The 32-bit integer type of `d`'s index (searched in `defs`, then in the body so far).
    fn index_type(&self, d: &Dyn, defs: &HashMap<u32, Inst>, body: &[Inst]) -> Result<u32, String> {
        let ty = defs
            .get(&d.index)
            .map(|i| i[1])
            .or_else(|| self.value_type.get(&d.index).copied())
            .or_else(|| body.iter().rev().find(|i| i.len() > 2 && i[2] == d.index && !NO_RESULT.contains(&op(i))).map(|i| i[1]))
            .ok_or("an index of unknown type")?;
        if self.int_width.get(&ty) != Some(&32) {
            return Err("an array of textures indexed by a non-32-bit integer".into());
        }
        Ok(ty)
    }

    /// The call that replaces `u`, one of whose operands is `dyn_id` (the dynamic element
    /// `d`); the generated function it calls is appended to `self.helpers`.
    fn helper(&mut self, u: &Inst, dyn_id: u32, d: &Dyn, defs: &HashMap<u32, Inst>, dyns: &HashMap<u32, Dyn>) -> Result<Inst, String> {
        let o = op(u);
        let (has_result, ids): (bool, Vec<usize>) = if o == OP_FUNCTION_CALL {
            (true, (4..u.len()).collect())
        } else {
            let (r, mask) = image_op(o).ok_or_else(|| format!("SPIR-V opcode {o}"))?;
            (r, ((if r { 3 } else { 1 })..u.len()).filter(|k| *k != mask).collect())
        };
        let mut rt = if has_result { u[1] } else { self.void };
        // naga gives a size query u32 whatever SPIR-V says, so an OpPhi of the signed type
        // would store a u32: query unsigned, then bitcast. For an arrayed image naga reads
        // width and height only (check_arrayed_size_queries let only .x / .y be used): the
        // function returns those two.
        let unsigned_query = if matches!(o, 103 | 104 | 106 | 107) { self.unsigned_of(rt) } else { None };
        let arrayed_query = unsigned_query.is_some()
            && matches!(o, 103 | 104)
            && d.chain.last().is_some_and(|c| self.arrayed.contains(&c[1]))
            && self.vector_size.get(&rt) == Some(&3);
        let mut query_xy = None;
        if arrayed_query {
            let comp = self.vector_of[&rt];
            rt = self.types.get(&mut self.bound, OP_TYPE_VECTOR, &[comp, 2]);
            let uint = self.types.get(&mut self.bound, OP_TYPE_INT, &[32, 0]);
            query_xy = Some(self.types.get(&mut self.bound, OP_TYPE_VECTOR, &[uint, 2]));
        }
        // operands of the chain (after its load) and of `u` that are neither the element
        // nor module-scope ids: parameters, or loads done again
        let mut params: Vec<u32> = Vec::new();
        let mut sources: HashMap<u32, Source> = HashMap::new();
        let chain_ids: HashSet<u32> = d.chain.iter().map(|c| c[2]).collect();
        let mut operand_words: Vec<u32> = d.chain.iter().skip(1).flat_map(|c| c[3..].to_vec()).collect();
        operand_words.extend(ids.iter().map(|k| u[*k]));
        for w in operand_words {
            if w == dyn_id || chain_ids.contains(&w) || sources.contains_key(&w) {
                continue;
            }
            if dyns.contains_key(&w) {
                return Err("two dynamically indexed arrays of textures in one instruction".into());
            }
            let src = if self.globals.contains(&w) {
                Source::Keep
            } else {
                let def = defs.get(&w).ok_or_else(|| format!("operand %{w} is used before its definition"))?;
                if op(def) == OP_LOAD && self.uniform_constant_vars.contains(&def[3]) {
                    Source::Reload(w)
                } else {
                    params.push(w);
                    Source::Param(params.len() - 1)
                }
            };
            sources.insert(w, src);
        }
        let idx_ty = self.index_type(d, defs, &[])?;
        let param_types: Vec<u32> = params.iter().map(|p| defs[p][1]).collect();
        let mut fty_ops = vec![rt, idx_ty];
        fty_ops.extend(&param_types);
        let fty = self.types.get(&mut self.bound, OP_TYPE_FUNCTION, &fty_ops);
        let n = self.arrays[&d.array].vars.len();
        let fid = self.fresh();
        let mut nm = vec![fid];
        nm.extend(string_words(&format!("{}_element_switch", self.arrays[&d.array].name)));
        self.helper_names.push(make(OP_NAME, &nm));
        let pidx = self.fresh();
        let pids: Vec<u32> = params.iter().map(|_| self.fresh()).collect();
        let (entry, merge) = (self.fresh(), self.fresh());
        let cases: Vec<u32> = (0..n).map(|_| self.fresh()).collect();
        let mut f = vec![make(OP_FUNCTION, &[rt, fid, 0, fty]), make(OP_FUNCTION_PARAMETER, &[idx_ty, pidx])];
        for (p, t) in pids.iter().zip(&param_types) {
            f.push(make(OP_FUNCTION_PARAMETER, &[*t, *p]));
        }
        f.push(make(OP_LABEL, &[entry]));
        f.push(make(OP_SELECTION_MERGE, &[merge, 0]));
        let mut sw = vec![pidx, cases[0]];
        for (k, c) in cases.iter().enumerate().skip(1) {
            sw.extend([k as u32, *c]);
        }
        f.push(make(OP_SWITCH, &sw));
        let mut phi = vec![rt, self.fresh()];
        for (k, case) in cases.iter().enumerate() {
            f.push(make(OP_LABEL, &[*case]));
            let var = self.arrays[&d.array].vars[k];
            let mut local: HashMap<u32, u32> = HashMap::new(); // original id -> id in this case
            local.insert(dyn_id, var);
            let mut ctx = Case { local: &mut local, sources: &sources, pids: &pids, defs, f: &mut f, bound: &mut self.bound };
            for (ci, c) in d.chain.iter().enumerate() {
                let mut c2 = c.clone();
                if ci == 0 {
                    c2[3] = var;
                } else {
                    for w in c2.iter_mut().skip(3) {
                        *w = ctx.resolve(*w);
                    }
                }
                c2[2] = ctx.fresh();
                ctx.local.insert(c[2], c2[2]);
                ctx.f.push(c2);
            }
            let mut u2 = u.clone();
            for &p in &ids {
                u2[p] = ctx.resolve(u[p]);
            }
            if has_result {
                u2[2] = ctx.fresh();
                if let Some(query_ty) = unsigned_query {
                    let mut q = u2[2];
                    u2[1] = query_ty;
                    ctx.f.push(u2.clone());
                    if let Some(xy) = query_xy {
                        let s = ctx.fresh();
                        ctx.f.push(make(OP_VECTOR_SHUFFLE, &[xy, s, q, q, 0, 1]));
                        q = s;
                    }
                    u2 = make(OP_BITCAST, &[rt, ctx.fresh(), q]);
                }
                phi.extend([u2[2], *case]);
            }
            ctx.f.push(u2);
            ctx.f.push(make(OP_BRANCH, &[merge]));
        }
        f.push(make(OP_LABEL, &[merge]));
        if has_result && rt != self.void {
            let r = phi[1];
            f.push(make(OP_PHI, &phi));
            f.push(make(OP_RETURN_VALUE, &[r]));
        } else {
            f.push(make(OP_RETURN, &[]));
        }
        f.push(make(OP_FUNCTION_END, &[]));
        self.helpers.extend(f);
        let res = if has_result { u[2] } else { self.fresh() };
        let mut call = vec![rt, res, fid, d.index];
        call.extend(&params);
        Ok(make(OP_FUNCTION_CALL, &call))
    }
}

/// Arrays of textures/samplers -> one variable per element; the arrays made so.
pub fn scalarize(words: &[u32]) -> Result<Option<(Vec<u32>, Vec<ArrayInfo>)>, String> {
    let Ok((header, insts)) = parse(words) else { return Ok(None) };
    let end = globals_end(&insts);
    let mut opaque: HashMap<u32, &'static str> = HashMap::new();
    let mut array_of: HashMap<u32, (u32, u32)> = HashMap::new();
    let mut pointers: HashMap<u32, (u32, u32)> = HashMap::new();
    let mut constants: HashMap<u32, u32> = HashMap::new();
    let mut names: HashMap<u32, String> = HashMap::new();
    let mut sets: HashMap<u32, u32> = HashMap::new();
    let mut bindings: HashMap<u32, u32> = HashMap::new();
    let mut pass = Pass {
        bound: header[3],
        types: Types::scan(&insts),
        void: 0,
        int_width: HashMap::new(),
        signed_int: HashSet::new(),
        vector_size: HashMap::new(),
        vector_of: HashMap::new(),
        arrayed: HashSet::new(),
        globals: HashSet::new(),
        uniform_constant_vars: HashSet::new(),
        storage_class: HashMap::new(),
        value_type: HashMap::new(),
        arrays: HashMap::new(),
        constants: HashMap::new(),
        helpers: Vec::new(),
        helper_names: Vec::new(),
    };
    for i in &insts[..end] {
        let o = op(i);
        match o {
            OP_NAME => {
                names.insert(i[1], literal_string(&i[2..]));
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_DESCRIPTOR_SET => {
                sets.insert(i[1], i[3]);
            }
            OP_DECORATE if i.len() >= 4 && i[2] == DEC_BINDING => {
                bindings.insert(i[1], i[3]);
            }
            OP_TYPE_VOID => pass.void = i[1],
            OP_TYPE_INT => {
                pass.int_width.insert(i[1], i[2]);
                if i[3] == 1 {
                    pass.signed_int.insert(i[1]);
                }
            }
            OP_TYPE_VECTOR => {
                pass.vector_size.insert(i[1], i[3]);
                pass.vector_of.insert(i[1], i[2]);
            }
            OP_TYPE_IMAGE => {
                if i.len() > 5 && i[5] == 1 {
                    pass.arrayed.insert(i[1]);
                }
                opaque.insert(i[1], if i.len() > 8 && i[7] == 2 { "storage_texture" } else { "texture" });
            }
            OP_TYPE_SAMPLER => {
                opaque.insert(i[1], "sampler");
            }
            OP_TYPE_SAMPLED_IMAGE => {
                opaque.insert(i[1], "combined_image_sampler");
            }
            OP_TYPE_ARRAY => {
                array_of.insert(i[1], (i[2], i[3]));
            }
            OP_TYPE_POINTER => {
                pointers.insert(i[1], (i[2], i[3]));
            }
            OP_CONSTANT if i.len() >= 4 => {
                constants.insert(i[2], i[3]);
                pass.constants.entry((i[1], i[3])).or_insert(i[2]);
            }
            _ => {}
        }
        // module-scope ids: types, imports and strings define word 1, the rest word 2
        let def = if (19..=39).contains(&o) || matches!(o, OP_EXT_INST_IMPORT | OP_STRING | OP_DECORATION_GROUP) || o == 322 {
            i.get(1)
        } else if (41..=52).contains(&o) || matches!(o, 1 | OP_VARIABLE) {
            if i.len() > 2 {
                pass.value_type.insert(i[2], i[1]);
            }
            i.get(2)
        } else {
            None
        };
        if let Some(d) = def {
            pass.globals.insert(*d);
        }
        if o == OP_VARIABLE {
            pass.storage_class.insert(i[2], i[3]);
            if i[3] == SC_UNIFORM_CONSTANT {
                pass.uniform_constant_vars.insert(i[2]);
            }
        }
    }
    for i in &insts[end..] {
        if op(i) == OP_FUNCTION {
            pass.globals.insert(i[2]);
        }
    }
    // the arrays, in order of (set, binding)
    let mut found: Vec<(u32, u32, u32, u32, u32, &'static str)> = Vec::new(); // set, binding, var, element type, size, kind
    for i in &insts[..end] {
        if op(i) != OP_VARIABLE || i[3] != SC_UNIFORM_CONSTANT {
            continue;
        }
        let Some(&(_, pointee)) = pointers.get(&i[1]) else { continue };
        let Some(&(elem, len)) = array_of.get(&pointee) else { continue };
        let name = names.get(&i[2]).cloned().unwrap_or_else(|| format!("_{}", i[2]));
        if let Some((inner, _)) = array_of.get(&elem) {
            if opaque.contains_key(inner) {
                return Err(format!("'{name}' is an array of arrays of textures or samplers, which is not supported"));
            }
        }
        let Some(&kind) = opaque.get(&elem) else { continue };
        let Some(&n) = constants.get(&len) else {
            return Err(format!("array of textures or samplers '{name}' sized by a specialization constant is not supported"));
        };
        let (Some(&set), Some(&binding)) = (sets.get(&i[2]), bindings.get(&i[2])) else {
            return Err(format!("array of textures or samplers '{name}' has no set/binding"));
        };
        found.push((set, binding, i[2], elem, n, kind));
    }
    if found.is_empty() {
        return Ok(None);
    }
    found.sort();
    let mut taken: BTreeSet<(u32, u32)> = BTreeSet::new();
    for (id, b) in &bindings {
        if let Some(s) = sets.get(id) {
            taken.insert((*s, *b));
        }
    }
    let mut infos = Vec::new();
    let mut new_vars: Vec<Inst> = Vec::new();
    let mut elem_binding: HashMap<u32, u32> = HashMap::new();
    for &(set, binding, var, elem, n, kind) in &found {
        let ptr = pass.types.get(&mut pass.bound, OP_TYPE_POINTER, &[SC_UNIFORM_CONSTANT, elem]);
        let name = names.get(&var).cloned().unwrap_or_else(|| format!("_{var}"));
        let mut vars = Vec::new();
        let mut elements = Vec::new();
        for k in 0..n {
            let v = pass.fresh();
            let b = if k == 0 {
                binding
            } else {
                let top = taken.range((set, 0)..=(set, u32::MAX)).next_back().map(|x| x.1).unwrap_or(0);
                top + 1
            };
            taken.insert((set, b));
            elem_binding.insert(v, b);
            new_vars.push(make(OP_VARIABLE, &[ptr, v, SC_UNIFORM_CONSTANT]));
            pass.globals.insert(v);
            pass.uniform_constant_vars.insert(v);
            vars.push(v);
            elements.push((format!("{name}_{k}"), b));
        }
        infos.push(ArrayInfo { name: name.clone(), set, binding, kind, elements });
        pass.arrays.insert(var, Array { vars, name });
    }
    let mut out: Vec<Inst> = Vec::with_capacity(insts.len() + 64);
    for i in &insts[..end] {
        let o = op(i);
        let target = if matches!(o, OP_NAME | OP_DECORATE) { Some(i[1]) } else { None };
        match (o, target.and_then(|t| pass.arrays.get(&t))) {
            (OP_NAME, Some(a)) => {
                for (k, v) in a.vars.iter().enumerate() {
                    let mut w = vec![*v];
                    w.extend(string_words(&format!("{}_{k}", a.name)));
                    out.push(make(OP_NAME, &w));
                }
            }
            (OP_DECORATE, Some(a)) => {
                for v in &a.vars {
                    let mut d = i.clone();
                    d[1] = *v;
                    if i[2] == DEC_BINDING {
                        d[3] = elem_binding[v];
                    }
                    out.push(d);
                }
            }
            _ if o == OP_VARIABLE && pass.arrays.contains_key(&i[2]) => {}
            _ if o == OP_ENTRY_POINT => {
                let start = entry_interface_start(i);
                let mut e = i[..start].to_vec();
                for w in &i[start..] {
                    match pass.arrays.get(w) {
                        Some(a) => e.extend(&a.vars),
                        None => e.push(*w),
                    }
                }
                out.push(e);
            }
            _ => out.push(i.clone()),
        }
    }
    let mut body: Vec<Inst> = Vec::with_capacity(insts.len() - end + 64);
    let mut defs: HashMap<u32, Inst> = HashMap::new();
    let mut alias: HashMap<u32, u32> = HashMap::new();
    let mut dyns: HashMap<u32, Dyn> = HashMap::new();
    for i in &insts[end..] {
        let o = op(i);
        if o == OP_FUNCTION {
            defs.clear();
        }
        if !NO_RESULT.contains(&o) && o != OP_LABEL && i.len() >= 3 {
            defs.entry(i[2]).or_insert_with(|| i.clone());
        }
        match o {
            OP_ACCESS_CHAIN | OP_IN_BOUNDS_ACCESS_CHAIN if pass.arrays.contains_key(&i[3]) => {
                let a = &pass.arrays[&i[3]];
                if i.len() != 5 {
                    return Err(format!("an access chain into array of textures '{}' with more than one index", a.name));
                }
                match constants.get(&i[4]) {
                    Some(&k) if (k as usize) < a.vars.len() => {
                        alias.insert(i[2], a.vars[k as usize]);
                    }
                    Some(&k) => return Err(format!("'{}[{k}]' is out of range (size {})", a.name, a.vars.len())),
                    None => {
                        dyns.insert(i[2], Dyn { array: i[3], index: i[4], chain: vec![] });
                    }
                }
                continue;
            }
            OP_LOAD | OP_IMAGE_TEXEL_POINTER if alias.contains_key(&i[3]) => {
                let mut l = i.clone();
                l[3] = alias[&i[3]];
                defs.insert(i[2], l.clone()); // a load of the element variable: done again in a switch
                body.push(l);
                continue;
            }
            OP_LOAD if dyns.get(&i[3]).is_some_and(|d| d.chain.is_empty()) => {
                let mut d = dyns[&i[3]].clone();
                d.chain.push(i.clone());
                dyns.insert(i[2], d);
                continue;
            }
            OP_IMAGE | OP_SAMPLED_IMAGE if i[3..].iter().any(|w| dyns.contains_key(w)) => {
                let ds: Vec<&Dyn> = i[3..].iter().filter_map(|w| dyns.get(w)).collect();
                if ds.len() > 1 {
                    return Err("two dynamically indexed arrays of textures in one instruction".into());
                }
                let mut d = ds[0].clone();
                d.chain.push(i.clone());
                dyns.insert(i[2], d);
                continue;
            }
            OP_FUNCTION_CALL => {
                if let Some(a) = i[4..].iter().find_map(|w| pass.arrays.get(w)) {
                    return Err(format!("the whole array of textures '{}' passed to a function (pass an element)", a.name));
                }
                let mut c = i.clone();
                for w in c.iter_mut().skip(4) {
                    if let Some(v) = alias.get(w) {
                        *w = *v;
                    }
                }
                let ds: Vec<u32> = c[4..].iter().copied().filter(|w| dyns.contains_key(w)).collect();
                if let Some(first) = ds.first() {
                    let d = dyns[first].clone();
                    body.push(pass.helper(&c, *first, &d, &defs, &dyns)?);
                } else {
                    body.push(c);
                }
                continue;
            }
            _ => {}
        }
        if let Some((has_result, _)) = image_op(o) {
            let img = if has_result { 3 } else { 1 };
            if let Some(d) = dyns.get(&i[img]).cloned() {
                if IMPLICIT_LOD.contains(&o) && !pass.uniform_index(d.index, &defs) {
                    pass.select_all(i, &d, &mut body)?;
                } else {
                    body.push(pass.helper(i, i[img], &d, &defs, &dyns)?);
                }
                continue;
            }
            body.push(i.clone());
            continue;
        }
        // anything else that sees an array, an element pointer or a dynamic element
        if !LITERAL_OPERANDS.contains(&o) {
            let from = if o == OP_EXT_INST { 5 } else { 1 };
            if let Some(w) = i.iter().skip(from).find(|w| pass.arrays.contains_key(w) || alias.contains_key(w) || dyns.contains_key(w)) {
                let what = match pass.arrays.get(w) {
                    Some(a) => format!("the whole array of textures '{}'", a.name),
                    None if alias.contains_key(w) => "an element of an array of textures".to_string(),
                    None => "a dynamically indexed element of an array of textures".to_string(),
                };
                let by = match o {
                    OP_IMAGE_TEXEL_POINTER => "an image atomic (OpImageTexelPointer)".to_string(),
                    62 | 63 | 64 | 83 => "a copy or store".to_string(),
                    OP_PHI => "a phi (a value chosen by control flow)".to_string(),
                    _ => format!("SPIR-V opcode {o}"),
                };
                return Err(format!("{what} used by {by} (only indexing it and using the element is supported)"));
            }
        }
        body.push(i.clone());
    }
    // the arrays' pointer and array types, when nothing else uses them: naga declares every
    // type, and an array of textures makes its WGSL writer `enable wgpu_binding_array`
    let mut placed = out;
    for &(_, _, var, _, _, _) in &found {
        let ptr_ty = insts[..end].iter().find(|i| op(i) == OP_VARIABLE && i[2] == var).map(|i| i[1]).unwrap_or(0);
        let arr_ty = pointers.get(&ptr_ty).map(|p| p.1).unwrap_or(0);
        for t in [ptr_ty, arr_ty] {
            // where a type id can stand: a pointer's pointee, an array's element, a function
            // type's operands, a result type (the annotations of the type go with it)
            let used = placed.iter().chain(body.iter()).any(|i| match op(i) {
                OP_TYPE_POINTER => i[3] == t,
                OP_TYPE_ARRAY => i[2] == t,
                OP_TYPE_FUNCTION => i[2..].contains(&t),
                o if (19..=39).contains(&o) || matches!(o, OP_NAME | OP_DECORATE | 6 | 72) => false,
                o => !NO_RESULT.contains(&o) && i.len() > 2 && i[1] == t,
            });
            if !used {
                placed.retain(|i| !(matches!(op(i), OP_TYPE_POINTER | OP_TYPE_ARRAY | OP_NAME | OP_DECORATE) && i[1] == t));
            }
        }
    }
    // names of the generated functions with the other names (before the annotations)
    let at = placed.iter().rposition(|i| op(i) == OP_NAME).map(|p| p + 1)
        .or_else(|| placed.iter().position(|i| op(i) == OP_DECORATE))
        .unwrap_or(0);
    placed.splice(at..at, std::mem::take(&mut pass.helper_names));
    placed.extend(std::mem::take(&mut pass.types.new));
    placed.extend(new_vars);
    placed.extend(body);
    placed.extend(std::mem::take(&mut pass.helpers));
    Ok(Some((assemble(header, pass.bound, &placed), infos)))
}
