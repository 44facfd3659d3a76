// Builds the C++ shim over glslang and links Debian's static glslang + SPIRV-Tools libraries.
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-changed=src/glslang_shim.cpp");
    println!("cargo:rerun-if-changed=build.rs");

    cc::Build::new()
        .cpp(true)
        .file("src/glslang_shim.cpp")
        .flag_if_supported("-std=c++17")
        .flag_if_supported("-Wno-unused-parameter")
        .include("/usr/include")
        .compile("glslang_shim");

    let libdir = std::env::var("TOONFLECT_GLSLANG_LIBDIR")
        .unwrap_or_else(|_| "/usr/lib/x86_64-linux-gnu".to_string());
    println!("cargo:rustc-link-search=native={libdir}");
    // Order matters for static archives: users before providers.
    for lib in [
        "SPIRV",
        "glslang",
        "MachineIndependent",
        "GenericCodeGen",
        "OSDependent",
        "OGLCompiler",
        "HLSL",
        "glslang-default-resource-limits",
        "SPIRV-Tools-opt",
        "SPIRV-Tools",
    ] {
        println!("cargo:rustc-link-lib=static={lib}");
    }
    println!("cargo:rustc-link-lib=dylib=stdc++");
    println!("cargo:rustc-link-lib=dylib=pthread");
    println!("cargo:rustc-link-lib=dylib=m");

    // Debian package versions, recorded for `toonflect-native version`.
    for (var, pkg) in [
        ("TOONFLECT_GLSLANG_PKG", "glslang-dev"),
        ("TOONFLECT_SPIRV_TOOLS_PKG", "spirv-tools"),
    ] {
        let v = Command::new("dpkg-query")
            .args(["-W", "-f=${Version}", pkg])
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .unwrap_or_default();
        println!("cargo:rustc-env={var}={v}");
    }

    // The exact naga version from Cargo.lock (the crate is pinned with `=`).
    let lock = std::fs::read_to_string("Cargo.lock").unwrap_or_default();
    let mut naga = String::new();
    let mut in_naga = false;
    for line in lock.lines() {
        if line == "name = \"naga\"" {
            in_naga = true;
        } else if in_naga && line.starts_with("version = ") {
            naga = line.trim_start_matches("version = ").trim_matches('"').to_string();
            break;
        } else if line.is_empty() {
            in_naga = false;
        }
    }
    println!("cargo:rerun-if-changed=Cargo.lock");
    println!("cargo:rustc-env=TOONFLECT_NAGA_VERSION={naga}");
}
