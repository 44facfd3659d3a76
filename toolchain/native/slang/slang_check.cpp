// slang_check: compile one HLSL file as shipped with Slang's compiler (the second HLSL front
// end, from pip slangpy's libslang-compiler.so) to SPIR-V, for toonflect's extra HLSL check.
//
// Contract
// - usage: slang_check FILE.hlsl STAGE ENTRY OUT.spv   (STAGE: vertex | fragment | compute)
// - The text is compiled unmodified (no toonflect rewrites) as an HLSL source file, for a
//   SPIR-V 1.3 target; Slang's diagnostics go to stderr as Slang prints them.
// - Exit 0: OUT.spv written; 1: Slang rejected the file (diagnostics say why); 2: usage or
//   I/O error.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "slang.h"

static void show(slang::IBlob* diag) {
    if (diag) {
        fwrite(diag->getBufferPointer(), 1, diag->getBufferSize(), stderr);
        diag->release();
    }
}

int main(int argc, char** argv) {
    if (argc != 5) {
        fprintf(stderr, "usage: slang_check FILE.hlsl vertex|fragment|compute ENTRY OUT.spv\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        fprintf(stderr, "%s: cannot read\n", argv[1]);
        return 2;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    std::string source = ss.str();
    SlangStage stage = !strcmp(argv[2], "vertex") ? SLANG_STAGE_VERTEX
                       : !strcmp(argv[2], "fragment") ? SLANG_STAGE_FRAGMENT
                       : !strcmp(argv[2], "compute") ? SLANG_STAGE_COMPUTE : SLANG_STAGE_NONE;
    if (stage == SLANG_STAGE_NONE) {
        fprintf(stderr, "unknown stage %s\n", argv[2]);
        return 2;
    }
    slang::IGlobalSession* global = nullptr;
    if (SLANG_FAILED(slang::createGlobalSession(&global))) {
        fprintf(stderr, "slang: createGlobalSession failed\n");
        return 2;
    }
    slang::TargetDesc target = {};
    target.format = SLANG_SPIRV;
    target.profile = global->findProfile("spirv_1_3");
    slang::SessionDesc desc = {};
    desc.targets = &target;
    desc.targetCount = 1;
    slang::ISession* session = nullptr;
    if (SLANG_FAILED(global->createSession(desc, &session))) {
        fprintf(stderr, "slang: createSession failed\n");
        return 2;
    }
    slang::IBlob* diag = nullptr;
    // a path ending in .hlsl: Slang reads the text as HLSL
    slang::IModule* module = session->loadModuleFromSourceString("shipped", argv[1], source.c_str(), &diag);
    show(diag);
    if (!module) return 1;
    slang::IEntryPoint* entry = nullptr;
    diag = nullptr;
    module->findAndCheckEntryPoint(argv[3], stage, &entry, &diag);
    show(diag);
    if (!entry) return 1;
    slang::IComponentType* parts[] = {module, entry};
    slang::IComponentType* composed = nullptr;
    diag = nullptr;
    session->createCompositeComponentType(parts, 2, &composed, &diag);
    show(diag);
    if (!composed) return 1;
    slang::IComponentType* linked = nullptr;
    diag = nullptr;
    composed->link(&linked, &diag);
    show(diag);
    if (!linked) return 1;
    slang::IBlob* code = nullptr;
    diag = nullptr;
    linked->getEntryPointCode(0, 0, &code, &diag);
    show(diag);
    if (!code) return 1;
    std::ofstream out(argv[4], std::ios::binary);
    out.write(static_cast<const char*>(code->getBufferPointer()), code->getBufferSize());
    return out ? 0 : 2;
}
