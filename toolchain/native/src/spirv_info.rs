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
    if bytes.len() % 4 != 0 {
        return Err(format!("SPIR-V byte length {} is not a multiple of 4", bytes.len()));
    }
    Ok(bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect())
}

pub fn bytes_from_words(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}
