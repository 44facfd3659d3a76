//! Target-independent reflection of one entry point of a naga module.

use naga::common::wgsl::{ToWgsl, TryToWgsl, TypeContext};
use naga::proc::Layouter;
use naga::{AddressSpace, Binding, Handle, ImageClass, Module, ScalarKind, StorageAccess, Type, TypeInner};
use serde_json::{json, Map, Value};

use crate::spirv_info::SpirvInfo;

pub fn type_string(module: &Module, ty: Handle<Type>) -> String {
    module.to_ctx().type_to_string(ty)
}

fn access_str(access: StorageAccess) -> &'static str {
    let load = access.contains(StorageAccess::LOAD);
    let store = access.contains(StorageAccess::STORE);
    match (load, store) {
        (true, true) => "read_write",
        (false, true) => "write",
        _ => "read",
    }
}

/// Members of a struct type, with offsets and sizes from the module's layout.
fn struct_members(module: &Module, layouter: &Layouter, ty: Handle<Type>) -> Vec<Value> {
    let TypeInner::Struct { ref members, .. } = module.types[ty].inner else {
        return vec![];
    };
    members
        .iter()
        .map(|m| {
            let mut o = Map::new();
            o.insert("name".into(), json!(m.name));
            o.insert("offset".into(), json!(m.offset));
            describe_layout(module, layouter, m.ty, &mut o);
            Value::Object(o)
        })
        .collect()
}

/// size / type / (stride, length) / (members) of a type inside a buffer.
fn describe_layout(module: &Module, layouter: &Layouter, ty: Handle<Type>, o: &mut Map<String, Value>) {
    let inner = &module.types[ty].inner;
    let runtime_sized = matches!(inner, TypeInner::Array { size: naga::ArraySize::Dynamic, .. });
    if runtime_sized {
        o.insert("size".into(), Value::Null);
    } else {
        o.insert("size".into(), json!(layouter[ty].size));
    }
    o.insert("type".into(), json!(type_string(module, ty)));
    match *inner {
        TypeInner::Struct { .. } => {
            o.insert("members".into(), Value::Array(struct_members(module, layouter, ty)));
        }
        TypeInner::Array { base, size, stride } => {
            o.insert("stride".into(), json!(stride));
            let length = match size {
                naga::ArraySize::Constant(n) => json!(n.get()),
                _ => Value::Null,
            };
            o.insert("length".into(), length);
            o.insert("element_type".into(), json!(type_string(module, base)));
            if let TypeInner::Struct { .. } = module.types[base].inner {
                o.insert("members".into(), Value::Array(struct_members(module, layouter, base)));
            }
        }
        _ => {}
    }
}

/// The buffer-block description: type_name, size, members (flattened when the block's
/// single member is itself a struct).
fn block(module: &Module, layouter: &Layouter, ty: Handle<Type>, o: &mut Map<String, Value>) {
    let t = &module.types[ty];
    let mut ty = ty;
    let mut flattened: Option<String> = None;
    if let TypeInner::Struct { ref members, .. } = t.inner {
        if members.len() == 1 && members[0].offset == 0 {
            if let TypeInner::Struct { .. } = module.types[members[0].ty].inner {
                flattened = members[0].name.clone().or(Some(String::new()));
                ty = members[0].ty;
            }
        }
    }
    let t = &module.types[ty];
    o.insert("type_name".into(), json!(t.name));
    match t.inner {
        TypeInner::Struct { span, .. } => {
            let members = struct_members(module, layouter, ty);
            // End of the last member (SPIR-V's view, what spirv-cross calls the block size;
            // a runtime array counts as zero bytes).
            let declared = members
                .iter()
                .map(|m| m["offset"].as_u64().unwrap_or(0) + m["size"].as_u64().unwrap_or(0))
                .max()
                .unwrap_or(0);
            o.insert("size".into(), json!(span));
            o.insert("declared_size".into(), json!(declared));
            o.insert("members".into(), Value::Array(members));
        }
        _ => {
            // A buffer whose type is not a struct (naga allows `var<uniform> x: vec4<f32>`).
            let mut m = Map::new();
            describe_layout(module, layouter, ty, &mut m);
            o.insert("size".into(), m.get("size").cloned().unwrap_or(Value::Null));
            o.insert("type".into(), json!(type_string(module, ty)));
            o.insert("members".into(), json!([]));
        }
    }
    if let Some(f) = flattened {
        o.insert("flattened_member".into(), json!(f));
    }
}

fn builtin_name(b: naga::BuiltIn) -> String {
    match b.try_to_wgsl() {
        Some(s) => s.to_string(),
        None => format!("{b:?}"),
    }
}

fn interpolation(i: Option<naga::Interpolation>) -> Value {
    match i {
        Some(i) => json!(i.to_wgsl()),
        None => Value::Null,
    }
}

fn sampling(s: Option<naga::Sampling>) -> Value {
    match s {
        Some(s) => json!(s.to_wgsl()),
        None => Value::Null,
    }
}

#[derive(Default)]
struct Io {
    locations: Vec<(u32, Value)>,
    builtins: Vec<String>,
}

fn collect_io(
    module: &Module,
    name: Option<&str>,
    ty: Handle<Type>,
    binding: Option<&Binding>,
    names: &std::collections::BTreeMap<u32, String>,
    is_input: bool,
    io: &mut Io,
) {
    match binding {
        Some(Binding::BuiltIn(b)) => io.builtins.push(builtin_name(*b)),
        Some(Binding::Location { location, interpolation: interp, sampling: samp, blend_src, .. }) => {
            let mut o = Map::new();
            o.insert("location".into(), json!(location));
            let n = names.get(location).cloned().or_else(|| name.map(|s| s.to_string()));
            o.insert("name".into(), json!(n));
            o.insert("type".into(), json!(type_string(module, ty)));
            if is_input {
                o.insert("interpolation".into(), interpolation(*interp));
                o.insert("sampling".into(), sampling(*samp));
            } else if let Some(bs) = blend_src {
                o.insert("blend_src".into(), json!(bs));
            }
            io.locations.push((*location, Value::Object(o)));
        }
        None => {
            if let TypeInner::Struct { ref members, .. } = module.types[ty].inner {
                for m in members {
                    collect_io(module, m.name.as_deref(), m.ty, m.binding.as_ref(), names, is_input, io);
                }
            }
        }
    }
}

pub fn resource_kind(module: &Module, space: AddressSpace, ty: Handle<Type>) -> &'static str {
    match space {
        AddressSpace::Uniform => "uniform_buffer",
        AddressSpace::Storage { .. } => "storage_buffer",
        AddressSpace::Handle => {
            let inner = match module.types[ty].inner {
                TypeInner::BindingArray { base, .. } => &module.types[base].inner,
                ref other => other,
            };
            match *inner {
                TypeInner::Image { class: ImageClass::Storage { .. }, .. } => "storage_texture",
                TypeInner::Image { .. } => "texture",
                TypeInner::Sampler { .. } => "sampler",
                TypeInner::AccelerationStructure { .. } => "acceleration_structure",
                _ => "other",
            }
        }
        _ => "other",
    }
}

pub fn reflect(
    module: &Module,
    info: &naga::valid::ModuleInfo,
    ep_index: usize,
    spv: &SpirvInfo,
) -> Result<Value, String> {
    let mut layouter = Layouter::default();
    layouter.update(module.to_ctx()).map_err(|e| format!("layout: {e}"))?;
    let ep = &module.entry_points[ep_index];
    let ep_info = info.get_entry_point(ep_index);

    let stage = match ep.stage {
        naga::ShaderStage::Vertex => "vert",
        naga::ShaderStage::Fragment => "frag",
        naga::ShaderStage::Compute => "comp",
        _ => "other",
    };

    let mut inputs = Io::default();
    for arg in &ep.function.arguments {
        collect_io(module, arg.name.as_deref(), arg.ty, arg.binding.as_ref(), &spv.input_names, true, &mut inputs);
    }
    let mut outputs = Io::default();
    if let Some(ref r) = ep.function.result {
        collect_io(module, None, r.ty, r.binding.as_ref(), &spv.output_names, false, &mut outputs);
    }
    inputs.locations.sort_by_key(|(l, _)| *l);
    outputs.locations.sort_by_key(|(l, _)| *l);
    inputs.builtins.sort();
    inputs.builtins.dedup();
    outputs.builtins.sort();
    outputs.builtins.dedup();

    let mut resources: Vec<((u32, u32), Value)> = Vec::new();
    let mut push_constants = Value::Null;
    for (handle, var) in module.global_variables.iter() {
        let used = !ep_info[handle].is_empty();
        if var.space == AddressSpace::Immediate {
            let mut o = Map::new();
            o.insert("name".into(), json!(var.name));
            o.insert("used".into(), json!(used));
            block(module, &layouter, var.ty, &mut o);
            push_constants = Value::Object(o);
            continue;
        }
        let Some(rb) = var.binding else { continue };
        let kind = resource_kind(module, var.space, var.ty);
        let mut o = Map::new();
        o.insert("set".into(), json!(rb.group));
        o.insert("binding".into(), json!(rb.binding));
        o.insert("name".into(), json!(var.name));
        o.insert("kind".into(), json!(kind));
        o.insert("used".into(), json!(used));
        let (base_ty, count) = match module.types[var.ty].inner {
            TypeInner::BindingArray { base, size } => (
                base,
                match size {
                    naga::ArraySize::Constant(n) => json!(n.get()),
                    _ => Value::Null,
                },
            ),
            _ => (var.ty, json!(1)),
        };
        if count != json!(1) {
            o.insert("count".into(), count);
        }
        match var.space {
            AddressSpace::Uniform => block(module, &layouter, base_ty, &mut o),
            AddressSpace::Storage { access } => {
                o.insert("access".into(), json!(access_str(access)));
                block(module, &layouter, base_ty, &mut o);
            }
            _ => match module.types[base_ty].inner {
                TypeInner::Image { dim, arrayed, class } => {
                    o.insert("dim".into(), json!(dim.to_wgsl()));
                    o.insert("arrayed".into(), json!(arrayed));
                    match class {
                        ImageClass::Sampled { kind, multi } => {
                            let st = match kind {
                                ScalarKind::Float => "float",
                                ScalarKind::Uint => "uint",
                                ScalarKind::Sint => "sint",
                                _ => "other",
                            };
                            o.insert("sample_type".into(), json!(st));
                            o.insert("multisampled".into(), json!(multi));
                        }
                        ImageClass::Depth { multi } => {
                            o.insert("sample_type".into(), json!("depth"));
                            o.insert("multisampled".into(), json!(multi));
                        }
                        ImageClass::Storage { format, access } => {
                            o.insert("format".into(), json!(format.to_wgsl()));
                            o.insert("access".into(), json!(access_str(access)));
                        }
                        ImageClass::External => {
                            o.insert("sample_type".into(), json!("external"));
                        }
                    }
                }
                TypeInner::Sampler { comparison } => {
                    o.insert("comparison".into(), json!(comparison));
                }
                _ => {
                    o.insert("type".into(), json!(type_string(module, base_ty)));
                }
            },
        }
        resources.push(((rb.group, rb.binding), Value::Object(o)));
    }
    resources.sort_by_key(|(k, _)| *k);

    let workgroup_size = if ep.stage == naga::ShaderStage::Compute {
        json!(ep.workgroup_size)
    } else {
        Value::Null
    };

    Ok(json!({
        "stage": stage,
        "entry_point": ep.name,
        "workgroup_size": workgroup_size,
        "inputs": inputs.locations.into_iter().map(|(_, v)| v).collect::<Vec<_>>(),
        "outputs": outputs.locations.into_iter().map(|(_, v)| v).collect::<Vec<_>>(),
        "builtins": {"inputs": inputs.builtins, "outputs": outputs.builtins},
        "resources": resources.into_iter().map(|(_, v)| v).collect::<Vec<_>>(),
        "push_constants": push_constants,
    }))
}
