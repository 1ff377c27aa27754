// The interpreter as a material whose eval program (programs/eval.comp) also writes the value of
// every traced instruction (core/graph_program.h, lowerGraphForTrace): slot s of point i at
// relevo_trace[s · u_tracePoints + i]. Node previews get every node's output in one pass.
#define RELEVO_INTERPRETER_TRACE
layout(std430, binding = 5) writeonly buffer RelevoTrace { vec4 relevo_trace[]; };
uniform int u_tracePoints;
void relevo_interpTrace(int slot, vec3 value) {
    relevo_trace[slot * u_tracePoints + int(gl_GlobalInvocationID.x)] = vec4(value, 0.0);
}
#pragma relevo include "interpreter/material.glsl"
