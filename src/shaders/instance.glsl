// Per-instance attributes of the instanced lit programs (render/instanceStream.ts writes them): the
// entity's TransformationMatrix and its ObjectMaterial, one record per object drawn, so a mesh's
// objects with the same lights go in one draw call.

in mat4 model;
in mat3 normal_matrix;
in vec3 diffuse;
in vec3 specular;
in vec3 ambient;
in uint shininess;
