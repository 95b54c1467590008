// The object a vertex belongs to, in the instanced programs. A batch's objects are drawn as one
// draw of replicated geometry (render/gpuMesh.ts): instance_copy says which copy of the mesh a
// vertex is, and so which record of the bound Instances range is its object's. A record
// (render/instanceStream.ts) holds the entity's TransformationMatrix and ObjectMaterial as bits,
// uvec4s, so shininess, a uint, is exact. SwiftShader runs each instance of an instanced draw as a
// draw of its own (bench/instancingCost.bench.ts); one draw of copies saves that per-object cost.

layout(std140) uniform Instances {
  highp uvec4 instance_records[INSTANCE_BLOCK_VEC4S];
};

in uint instance_copy;

highp vec4 instance_vector(int k) {
  return uintBitsToFloat(instance_records[int(instance_copy) * INSTANCE_RECORD_VEC4S + k]);
}

highp mat4 instance_model() {
  return mat4(instance_vector(0), instance_vector(1), instance_vector(2), instance_vector(3));
}

highp mat3 instance_normal_matrix() {
  return mat3(instance_vector(4).xyz, instance_vector(5).xyz, instance_vector(6).xyz);
}

// An emitter's record holds its emission colour where a lit object's holds its diffuse.
vec3 instance_diffuse() { return instance_vector(7).xyz; }
vec3 instance_specular() { return instance_vector(8).xyz; }
vec3 instance_ambient() { return instance_vector(9).xyz; }
// How much of the mirror image a reflective plane shows (its ObjectMaterial's reflectance).
float instance_reflectance() { return instance_vector(10).y; }
uint instance_shininess() { return instance_records[int(instance_copy) * INSTANCE_RECORD_VEC4S + 10].x; }
