// C ABI over glslang 12 (Debian's static libraries) and the SPIRV-Tools C API,
// for toonflect-native. Every function is called from one thread only.
//
// Memory: every pointer handed out (SPIR-V words, log strings) is malloc'ed here and
// must be released with tf_free.

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <glslang/Public/ShaderLang.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/build_info.h>
#include <spirv-tools/libspirv.h>

namespace {

char* dup_string(const std::string& s) {
    char* out = static_cast<char*>(std::malloc(s.size() + 1));
    if (out) {
        std::memcpy(out, s.data(), s.size());
        out[s.size()] = '\0';
    }
    return out;
}

bool g_initialized = false;

EShLanguage to_stage(int stage) {
    switch (stage) {
    case 0: return EShLangVertex;
    case 1: return EShLangFragment;
    default: return EShLangCompute;
    }
}

void append_log(std::string& log, const char* text) {
    if (text && *text) {
        log += text;
        if (log.back() != '\n') log += '\n';
    }
}

}  // namespace

extern "C" {

// Flags of tf_compile.
enum {
    TF_HLSL = 1,               // source is HLSL (else GLSL)
    TF_SPIRV = 2,              // generate SPIR-V for Vulkan 1.1 / SPIR-V 1.3 (else parse + link only)
    TF_INVERT_Y = 4,           // glslang --iy (HLSL round trip)
    TF_NO_STORAGE_FORMAT = 8,  // glslang --nsf
    TF_DEBUG_INFO = 16,        // glslang -g (OpLine/OpString); off by default
};

int tf_init(void) {
    if (!g_initialized) {
        g_initialized = glslang::InitializeProcess();
    }
    return g_initialized ? 1 : 0;
}

void tf_free(void* p) { std::free(p); }

// "12.0.0" from glslang's build_info.h.
const char* tf_glslang_version(void) {
    static std::string v = std::to_string(GLSLANG_VERSION_MAJOR) + "." +
                           std::to_string(GLSLANG_VERSION_MINOR) + "." +
                           std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR;
    return v.c_str();
}

const char* tf_glslang_glsl_version_string(void) { return glslang::GetGlslVersionString(); }
const char* tf_glslang_essl_version_string(void) { return glslang::GetEsslVersionString(); }
int tf_glslang_khronos_tool_id(void) { return glslang::GetKhronosToolId(); }
const char* tf_spirv_tools_version(void) { return spvSoftwareVersionDetailsString(); }

// Compile (TF_SPIRV) or only parse and link one shader.
// stage: 0 vert, 1 frag, 2 comp. entry: HLSL entry point (NULL/empty for GLSL = "main").
// Returns 1 on success. *log always receives a (possibly empty) string.
int tf_compile(int stage, const char* source, size_t source_len, const char* name,
               const char* entry, int flags, uint32_t** out_words, size_t* out_nwords,
               char** out_log) {
    *out_words = nullptr;
    *out_nwords = 0;
    *out_log = nullptr;
    std::string log;
    int ok = 0;
    try {
        if (!tf_init()) {
            *out_log = dup_string("glslang::InitializeProcess failed\n");
            return 0;
        }
        const EShLanguage lang = to_stage(stage);
        const bool hlsl = (flags & TF_HLSL) != 0;
        const bool spirv = (flags & TF_SPIRV) != 0;

        glslang::TShader shader(lang);
        const char* strings[1] = {source};
        const int lengths[1] = {static_cast<int>(source_len)};
        const char* names[1] = {name ? name : ""};
        shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);

        EShMessages messages = EShMsgDefault;
        if (spirv) {
            messages = static_cast<EShMessages>(messages | EShMsgSpvRules | EShMsgVulkanRules);
            shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, lang,
                               glslang::EShClientVulkan, 100);
            shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
            shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
        } else if (hlsl) {
            shader.setEnvInput(glslang::EShSourceHlsl, lang, glslang::EShClientNone, 0);
        }
        if (hlsl) {
            messages = static_cast<EShMessages>(messages | EShMsgReadHlsl);
            shader.setEntryPoint(entry && *entry ? entry : "main");
        }
        if (flags & TF_INVERT_Y) shader.setInvertY(true);
        if (flags & TF_NO_STORAGE_FORMAT) shader.setNoStorageFormat(true);

        // Same default version as glslangValidator (100, not forced): the source's #version wins.
        const bool parsed = shader.parse(GetDefaultResources(), 100, false, messages);
        append_log(log, shader.getInfoLog());
        append_log(log, shader.getInfoDebugLog());
        if (parsed) {
            glslang::TProgram program;
            program.addShader(&shader);
            const bool linked = program.link(messages);
            append_log(log, program.getInfoLog());
            append_log(log, program.getInfoDebugLog());
            if (linked) {
                ok = 1;
                if (spirv) {
                    std::vector<unsigned int> words;
                    spv::SpvBuildLogger logger;
                    glslang::SpvOptions options;
                    options.generateDebugInfo = (flags & TF_DEBUG_INFO) != 0;
                    // glslangValidator's default: the optimizer is on, which for HLSL means
                    // SPIRV-Tools legalization; GLSL is not optimized either way.
                    options.disableOptimizer = false;
                    options.optimizeSize = false;
                    options.validate = false;
                    glslang::GlslangToSpv(*program.getIntermediate(lang), words, &logger, &options);
                    const std::string msgs = logger.getAllMessages();
                    append_log(log, msgs.c_str());
                    if (words.empty()) {
                        ok = 0;
                        log += "ERROR: no SPIR-V generated\n";
                    } else {
                        *out_nwords = words.size();
                        *out_words = static_cast<uint32_t*>(std::malloc(words.size() * 4));
                        std::memcpy(*out_words, words.data(), words.size() * 4);
                    }
                }
            }
        }
    } catch (const std::exception& e) {
        log += std::string("ERROR: glslang threw: ") + e.what() + "\n";
        ok = 0;
    } catch (...) {
        log += "ERROR: glslang threw an unknown exception\n";
        ok = 0;
    }
    *out_log = dup_string(log);
    return ok;
}

// spirv-val with the given environment (0: vulkan1.1, 1: vulkan1.0, 2: vulkan1.2,
// 3: vulkan1.3, 4: universal1.3). Default validator options, like `spirv-val --target-env`.
int tf_spirv_validate(const uint32_t* words, size_t nwords, int env, char** out_log) {
    spv_target_env target = SPV_ENV_VULKAN_1_1;
    switch (env) {
    case 1: target = SPV_ENV_VULKAN_1_0; break;
    case 2: target = SPV_ENV_VULKAN_1_2; break;
    case 3: target = SPV_ENV_VULKAN_1_3; break;
    case 4: target = SPV_ENV_UNIVERSAL_1_3; break;
    default: break;
    }
    spv_context context = spvContextCreate(target);
    spv_validator_options options = spvValidatorOptionsCreate();
    spv_const_binary_t binary = {words, nwords};
    spv_diagnostic diagnostic = nullptr;
    const spv_result_t result = spvValidateWithOptions(context, options, &binary, &diagnostic);
    std::string log;
    if (diagnostic) {
        // Same shape as the spirv-val tool: "error: line <word index>: <message>".
        if (result != SPV_SUCCESS) {
            log += "error: line " + std::to_string(diagnostic->position.index) + ": ";
        }
        if (diagnostic->error) log += diagnostic->error;
        if (!log.empty() && log.back() != '\n') log += '\n';
        spvDiagnosticDestroy(diagnostic);
    }
    spvValidatorOptionsDestroy(options);
    spvContextDestroy(context);
    *out_log = dup_string(log);
    return result == SPV_SUCCESS ? 1 : 0;
}

}  // extern "C"
