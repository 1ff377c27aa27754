# relevo_gl: headless EGL context, RAII GL objects, programs, timers and render targets; only libepoxy, no window or UI.
add_library(relevo_gl STATIC
  headless_context.cpp
  program.cpp
  program_binary_cache.cpp
  gpu_timer.cpp
  render_target.cpp
  multisample_target.cpp)
target_include_directories(relevo_gl PUBLIC ${PROJECT_SOURCE_DIR})
# glm is header-only (uniform helpers take glm types); dl is used to probe for libEGL before epoxy would abort;
# relevo_core for its atomic file writer (the program binary cache).
target_link_libraries(relevo_gl PUBLIC PkgConfig::EPOXY glm::glm relevo_core PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(relevo_gl PRIVATE ${RELEVO_WARNINGS})
