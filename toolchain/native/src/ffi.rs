//! Safe wrappers over the C++ shim (`glslang_shim.cpp`): glslang 12 and the SPIRV-Tools C API.

use std::ffi::{c_char, c_int, CStr, CString};

extern "C" {
    fn tf_init() -> c_int;
    fn tf_free(p: *mut std::ffi::c_void);
    fn tf_glslang_version() -> *const c_char;
    fn tf_glslang_glsl_version_string() -> *const c_char;
    fn tf_glslang_khronos_tool_id() -> c_int;
    fn tf_spirv_tools_version() -> *const c_char;
    fn tf_compile(
        stage: c_int,
        source: *const c_char,
        source_len: usize,
        name: *const c_char,
        entry: *const c_char,
        flags: c_int,
        out_words: *mut *mut u32,
        out_nwords: *mut usize,
        out_log: *mut *mut c_char,
    ) -> c_int;
    fn tf_spirv_validate(words: *const u32, nwords: usize, env: c_int, out_log: *mut *mut c_char)
        -> c_int;
}

pub const HLSL: i32 = 1;
pub const SPIRV: i32 = 2;
pub const INVERT_Y: i32 = 4;
pub const NO_STORAGE_FORMAT: i32 = 8;
pub const DEBUG_INFO: i32 = 16;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    Vert,
    Frag,
    Comp,
}

impl Stage {
    pub fn parse(s: &str) -> Option<Stage> {
        match s {
            "vert" | "vertex" => Some(Stage::Vert),
            "frag" | "fragment" => Some(Stage::Frag),
            "comp" | "compute" => Some(Stage::Comp),
            _ => None,
        }
    }
    pub fn as_str(self) -> &'static str {
        match self {
            Stage::Vert => "vert",
            Stage::Frag => "frag",
            Stage::Comp => "comp",
        }
    }
    pub fn naga(self) -> naga::ShaderStage {
        match self {
            Stage::Vert => naga::ShaderStage::Vertex,
            Stage::Frag => naga::ShaderStage::Fragment,
            Stage::Comp => naga::ShaderStage::Compute,
        }
    }
    fn index(self) -> c_int {
        match self {
            Stage::Vert => 0,
            Stage::Frag => 1,
            Stage::Comp => 2,
        }
    }
}

pub fn init() -> bool {
    unsafe { tf_init() != 0 }
}

fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

pub fn glslang_version() -> String {
    cstr(unsafe { tf_glslang_version() })
}
pub fn glslang_glsl_version_string() -> String {
    cstr(unsafe { tf_glslang_glsl_version_string() })
}
pub fn glslang_tool_id() -> i32 {
    unsafe { tf_glslang_khronos_tool_id() }
}
pub fn spirv_tools_version() -> String {
    cstr(unsafe { tf_spirv_tools_version() })
}

pub struct Compiled {
    pub ok: bool,
    pub words: Vec<u32>,
    pub log: String,
}

/// Runs glslang on one shader. `flags` is a combination of HLSL / SPIRV / INVERT_Y /
/// NO_STORAGE_FORMAT. Without SPIRV the shader is only parsed and linked (glslangValidator
/// without -V).
pub fn compile(stage: Stage, source: &str, name: &str, entry: &str, flags: i32) -> Compiled {
    // Interior NULs cannot cross the C boundary for the name/entry; the source is passed with
    // its length, but glslang would stop at a NUL anyway, so reject it up front.
    if source.contains('\0') {
        return Compiled { ok: false, words: vec![], log: "ERROR: source contains a NUL byte\n".into() };
    }
    let name_c = CString::new(name.replace('\0', "")).unwrap();
    let entry_c = CString::new(entry.replace('\0', "")).unwrap();
    let mut words: *mut u32 = std::ptr::null_mut();
    let mut nwords: usize = 0;
    let mut log: *mut c_char = std::ptr::null_mut();
    let ok = unsafe {
        tf_compile(
            stage.index(),
            source.as_ptr() as *const c_char,
            source.len(),
            name_c.as_ptr(),
            entry_c.as_ptr(),
            flags,
            &mut words,
            &mut nwords,
            &mut log,
        )
    };
    let out_words = if words.is_null() {
        vec![]
    } else {
        let v = unsafe { std::slice::from_raw_parts(words, nwords) }.to_vec();
        unsafe { tf_free(words as *mut _) };
        v
    };
    let out_log = cstr(log);
    if !log.is_null() {
        unsafe { tf_free(log as *mut _) };
    }
    Compiled { ok: ok != 0, words: out_words, log: out_log }
}

/// Target environments `spirv_validate` understands.
pub fn target_env_index(env: &str) -> Option<i32> {
    match env {
        "vulkan1.1" => Some(0),
        "vulkan1.0" => Some(1),
        "vulkan1.2" => Some(2),
        "vulkan1.3" => Some(3),
        "universal1.3" | "spv1.3" => Some(4),
        _ => None,
    }
}

pub fn spirv_validate(words: &[u32], env: i32) -> (bool, String) {
    let mut log: *mut c_char = std::ptr::null_mut();
    let ok = unsafe { tf_spirv_validate(words.as_ptr(), words.len(), env, &mut log) };
    let s = cstr(log);
    if !log.is_null() {
        unsafe { tf_free(log as *mut _) };
    }
    (ok != 0, s)
}
