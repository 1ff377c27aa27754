# relevo_export: the engine targets of relevo export (Vulkan SPIR-V through glslang, HLSL and MSL
# through SPIRV-Cross). Linked into relevo only: the render-only build carries neither library.
find_package(glslang REQUIRED CONFIG)
pkg_check_modules(SPIRV_CROSS_C REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
add_library(relevo_export STATIC export_targets.cpp spirv_compile.cpp spirv_cross_targets.cpp)
target_include_directories(relevo_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(relevo_export PUBLIC relevo_render relevo_core PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
                      PkgConfig::SPIRV_CROSS_C)
target_compile_options(relevo_export PRIVATE ${RELEVO_WARNINGS})
# Debian builds glslang without RTTI: its classes have no typeinfo to link against, which
# UndefinedBehaviorSanitizer's vptr check (the sanitized CI build) would reference. The one file that
# uses glslang's classes is compiled like glslang itself.
set_source_files_properties(spirv_compile.cpp PROPERTIES COMPILE_OPTIONS "-fno-rtti")
