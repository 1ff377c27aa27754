# relevo_mesh_tests: the mesh loaders (app/mesh): the shipped meshes, OBJ and glTF of one shape, and the
# hostile meshes of tests/hostile/meshes/ (each refused with its code, file and line or JSON pointer,
# quickly; FIFOs and folders made by the test).
add_executable(relevo_mesh_tests mesh_loader_test.cpp mesh_hostile_test.cpp)
target_link_libraries(relevo_mesh_tests PRIVATE relevo_mesh relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_mesh_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_HOSTILE_DIR="${PROJECT_SOURCE_DIR}/tests/hostile")
target_compile_options(relevo_mesh_tests PRIVATE ${RELEVO_WARNINGS})
gtest_discover_tests(relevo_mesh_tests DISCOVERY_TIMEOUT 60)
