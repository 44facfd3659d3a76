//! A minimal SPIR-V scan for what naga's reader drops: the names of interface variables
//! (by storage class and location) and the entry points' execution models.

use std::collections::{BTreeMap, HashMap};

#[derive(Default, Debug)]
pub struct SpirvInfo {
    /// (location -> OpName) of Input variables.
    pub input_names: BTreeMap<u32, String>,
    /// (location -> OpName) of Output variables.
    pub output_names: BTreeMap<u32, String>,
    /// Execution models of the OpEntryPoints: "vert" / "frag" / "comp" / other.
    pub entry_points: Vec<(String, String)>,
}

fn literal_string(words: &[u32]) -> String {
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

pub fn scan(words: &[u32]) -> SpirvInfo {
    let mut info = SpirvInfo::default();
    if words.len() < 5 || words[0] != 0x0723_0203 {
        return info;
    }
    let mut names: HashMap<u32, String> = HashMap::new();
    let mut locations: HashMap<u32, u32> = HashMap::new();
    let mut vars: Vec<(u32, u32)> = Vec::new(); // (id, storage class)
    let mut i = 5;
    while i < words.len() {
        let op = words[i] & 0xffff;
        let len = (words[i] >> 16) as usize;
        if len == 0 || i + len > words.len() {
            break;
        }
        let inst = &words[i..i + len];
        match op {
            // OpEntryPoint
            15 if len >= 4 => {
                let model = match inst[1] {
                    0 => "vert",
                    4 => "frag",
                    5 => "comp",
                    _ => "other",
                };
                info.entry_points.push((literal_string(&inst[3..]), model.to_string()));
            }
            // OpName
            5 if len >= 3 => {
                names.insert(inst[1], literal_string(&inst[2..]));
            }
            // OpDecorate Location
            71 if len >= 4 && inst[2] == 30 => {
                locations.insert(inst[1], inst[3]);
            }
            // OpVariable
            59 if len >= 4 => vars.push((inst[2], inst[3])),
            _ => {}
        }
        i += len;
    }
    for (id, class) in vars {
        if let (Some(loc), Some(name)) = (locations.get(&id), names.get(&id)) {
            match class {
                1 => {
                    info.input_names.insert(*loc, name.clone());
                }
                3 => {
                    info.output_names.insert(*loc, name.clone());
                }
                _ => {}
            }
        }
    }
    info
}

pub fn words_from_bytes(bytes: &[u8]) -> Result<Vec<u32>, String> {
    if !bytes.len().is_multiple_of(4) {
        return Err(format!("SPIR-V byte length {} is not a multiple of 4", bytes.len()));
    }
    Ok(bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect())
}

pub fn bytes_from_words(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// glslang marks a `readonly buffer` block by decorating every *member* NonWritable, while
/// naga's SPIR-V reader only looks at decorations on the variable and so reads such buffers
/// as read_write (`RWByteAddressBuffer`, `var<storage, read_write>`, which WebGPU refuses in
/// vertex shaders). This returns a copy of the module with `OpDecorate %var NonWritable` added
/// to every variable whose block struct has all members NonWritable, or None if no variable
/// needs it. Only naga's input is changed; the SPIR-V handed out is glslang's.
pub fn propagate_nonwritable(words: &[u32]) -> Option<Vec<u32>> {
    if words.len() < 5 || words[0] != 0x0723_0203 {
        return None;
    }
    const NON_WRITABLE: u32 = 24;
    let mut member_counts: HashMap<u32, usize> = HashMap::new(); // struct -> member count
    let mut nonwritable_members: HashMap<u32, std::collections::BTreeSet<u32>> = HashMap::new();
    let mut var_nonwritable: std::collections::HashSet<u32> = Default::default();
    let mut pointers: HashMap<u32, u32> = HashMap::new(); // pointer type -> pointee
    let mut vars: Vec<(u32, u32)> = Vec::new(); // (var, pointer type)
    let mut last_decoration_end: Option<usize> = None;
    let mut i = 5;
    while i < words.len() {
        let op = words[i] & 0xffff;
        let len = (words[i] >> 16) as usize;
        if len == 0 || i + len > words.len() {
            return None;
        }
        let inst = &words[i..i + len];
        match op {
            // OpDecorate
            71 => {
                if len >= 3 && inst[2] == NON_WRITABLE {
                    var_nonwritable.insert(inst[1]);
                }
                last_decoration_end = Some(i + len);
            }
            // OpMemberDecorate
            72 => {
                if len >= 4 && inst[3] == NON_WRITABLE {
                    nonwritable_members.entry(inst[1]).or_default().insert(inst[2]);
                }
                last_decoration_end = Some(i + len);
            }
            // OpDecorationGroup / OpGroupDecorate / OpGroupMemberDecorate / OpDecorateId /
            // OpDecorateString / OpMemberDecorateString
            73 | 74 | 75 | 332 | 5632 | 5633 => last_decoration_end = Some(i + len),
            // OpTypeStruct
            30 => {
                member_counts.insert(inst[1], len - 2);
            }
            // OpTypePointer (result, storage class, type)
            32 if len >= 4 => {
                pointers.insert(inst[1], inst[3]);
            }
            // OpVariable (result type, result, storage class): Uniform (2) or StorageBuffer (12)
            59 if len >= 4 && (inst[3] == 2 || inst[3] == 12) => vars.push((inst[2], inst[1])),
            _ => {}
        }
        i += len;
    }
    let at = last_decoration_end?;
    let mut add: Vec<u32> = Vec::new();
    for (var, ptr) in vars {
        if var_nonwritable.contains(&var) {
            continue;
        }
        let Some(st) = pointers.get(&ptr) else { continue };
        let (Some(n), Some(nw)) = (member_counts.get(st), nonwritable_members.get(st)) else { continue };
        if *n > 0 && nw.len() == *n {
            add.extend_from_slice(&[(3 << 16) | 71, var, NON_WRITABLE]);
        }
    }
    if add.is_empty() {
        return None;
    }
    let mut out = Vec::with_capacity(words.len() + add.len());
    out.extend_from_slice(&words[..at]);
    out.extend_from_slice(&add);
    out.extend_from_slice(&words[at..]);
    Some(out)
}
