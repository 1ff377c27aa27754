#version 450 core
// One quad patch per instance, drawn without vertex buffers: the TES reads gl_TessCoord as (u, v)
// over the whole surface, so the vertex stage only forwards the instance.
// A frame of many instances may be split into several draws (see RenderSettings::instancesPerDraw);
// u_instanceBase is the first instance of this one.
uniform int u_instanceBase;
flat out int vInstance;

void main() {
    vInstance = gl_InstanceID + u_instanceBase;
}
