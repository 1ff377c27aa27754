#version 450 core
// One quad patch per instance, drawn without vertex buffers: the TES reads gl_TessCoord as (u, v)
// over the whole surface, so the vertex stage only forwards the instance.
flat out int vInstance;

void main() {
    vInstance = gl_InstanceID;
}
