# app/: GL layer, renderer, image I/O, editor and the relevo command line.
add_subdirectory(gl)
