# The independent export host (export_host: libepoxy, EGL, nlohmann-json and OpenImageIO only, no Relevo
# library) and relevo_export_tests, which drive relevo export, the host and relevo render.
add_executable(export_host host.cpp)
target_link_libraries(export_host PRIVATE PkgConfig::EPOXY PkgConfig::OIIO nlohmann_json::nlohmann_json)
target_compile_options(export_host PRIVATE ${RELEVO_WARNINGS})

find_program(RELEVO_EXPORT_GLSLANG_VALIDATOR glslangValidator)
if(NOT RELEVO_EXPORT_GLSLANG_VALIDATOR)
  set(RELEVO_EXPORT_GLSLANG_VALIDATOR "")
endif()
add_executable(relevo_export_tests export_host_test.cpp export_contents_test.cpp)
target_link_libraries(relevo_export_tests PRIVATE relevo_test_support PkgConfig::OIIO nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(relevo_export_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELEVO_BINARY="$<TARGET_FILE:relevo>"
  RELEVO_EXPORT_HOST="$<TARGET_FILE:export_host>"
  RELEVO_GLSLANG_VALIDATOR="${RELEVO_EXPORT_GLSLANG_VALIDATOR}")
target_compile_options(relevo_export_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_export_tests relevo export_host)
gtest_discover_tests(relevo_export_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
