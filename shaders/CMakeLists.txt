# Embeds every file under shaders/ into the library relevo_shaders, so relevo runs from any folder.
file(GLOB_RECURSE RELEVO_SHADER_FILES CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/*.tesc ${CMAKE_CURRENT_SOURCE_DIR}/*.tese ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
list(SORT RELEVO_SHADER_FILES)
set(RELEVO_SHADER_ABS "")
foreach(f ${RELEVO_SHADER_FILES})
  list(APPEND RELEVO_SHADER_ABS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(OUTPUT ${out}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} "-DFILES=${RELEVO_SHADER_FILES}" -DOUT=${out}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${RELEVO_SHADER_ABS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding shaders/" VERBATIM)
add_library(relevo_shaders STATIC ${out})
target_include_directories(relevo_shaders PUBLIC ${PROJECT_SOURCE_DIR})
