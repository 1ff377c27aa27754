// Object → world → clip transforms shared by every surface program.
uniform mat4 u_model;          // object → world
uniform mat3 u_normalMatrix;   // inverse transpose of u_model's upper 3×3
uniform mat4 u_viewProjection; // world → clip
uniform vec3 u_cameraWorld;    // eye position, world space
uniform mat4 u_modelInverse;   // world → object (POM moves the eye into object space)
