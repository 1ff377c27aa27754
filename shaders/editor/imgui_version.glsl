#version 450 core
// The GLSL version line Dear ImGui's OpenGL3 backend puts atop its own shaders (the editor passes
// this file's first line to ImGui_ImplOpenGL3_Init).
