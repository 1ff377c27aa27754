// The material's functions alone, with the noise library they call, for an engine's own shaders
// (relevo export writes it as material.glsl, with a header naming the functions and uniforms): no
// #version, no main, no surface. The noise reads the const-array permutation (NoiseLookup::ConstArray),
// which gives the same values as the table textures and needs no texture binding of the host's.
#pragma relevo material
