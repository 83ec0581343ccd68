// `inertigrasp plan --glb OUT`: the scene (plan_scene.hpp) as binary glTF 2.0
// through assimp's exporter (format id "glb2"). The aiScene is built by
// hand: one mesh, one material and one child node per part; assimp's
// aiScene destructor frees what is allocated here with new / new[].
#include "plan_scene.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <memory>

namespace inertigrasp::apps {
namespace {

/// Area-weighted vertex normals, so viewers shade spheres smoothly.
std::vector<Eigen::Vector3d> vertex_normals(const geometry::TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int c = 0; c < 3; ++c) normals[t[static_cast<std::size_t>(c)]] += n;
  }
  for (Eigen::Vector3d& n : normals) n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
  return normals;
}

aiMesh* to_ai_mesh(const ScenePart& part, unsigned material) {
  auto* mesh = new aiMesh();
  mesh->mName = aiString(part.name);
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mMaterialIndex = material;
  const auto nv = static_cast<unsigned>(part.mesh.vertices.size());
  const std::vector<Eigen::Vector3d> normals = vertex_normals(part.mesh);
  mesh->mNumVertices = nv;
  mesh->mVertices = new aiVector3D[nv];
  mesh->mNormals = new aiVector3D[nv];
  for (unsigned i = 0; i < nv; ++i) {
    const Eigen::Vector3d& v = part.mesh.vertices[i];
    mesh->mVertices[i] = aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z()));
    mesh->mNormals[i] = aiVector3D(static_cast<ai_real>(normals[i].x()), static_cast<ai_real>(normals[i].y()),
                                   static_cast<ai_real>(normals[i].z()));
  }
  const auto nf = static_cast<unsigned>(part.mesh.triangles.size());
  mesh->mNumFaces = nf;
  mesh->mFaces = new aiFace[nf];
  for (unsigned f = 0; f < nf; ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (unsigned c = 0; c < 3; ++c) face.mIndices[c] = static_cast<unsigned>(part.mesh.triangles[f][c]);
  }
  return mesh;
}

aiMaterial* to_ai_material(const ScenePart& part) {
  auto* material = new aiMaterial();
  const aiString name(part.name);
  material->AddProperty(&name, AI_MATKEY_NAME);
  const aiColor4D color(part.color[0], part.color[1], part.color[2], 1.0f);
  material->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
  material->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
  const float metallic = 0.0f, roughness = 0.8f;
  material->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  material->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  return material;
}

}  // namespace

void write_plan_glb(const std::vector<ScenePart>& parts, const std::string& file) {
  auto scene = std::make_unique<aiScene>();
  const auto n = static_cast<unsigned>(parts.size());
  scene->mRootNode = new aiNode("inertigrasp plan");
  scene->mNumMeshes = n;
  scene->mMeshes = new aiMesh*[n];
  scene->mNumMaterials = n;
  scene->mMaterials = new aiMaterial*[n];
  scene->mRootNode->mNumChildren = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  for (unsigned i = 0; i < n; ++i) {
    scene->mMeshes[i] = to_ai_mesh(parts[i], i);
    scene->mMaterials[i] = to_ai_material(parts[i]);
    auto* node = new aiNode(parts[i].name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{i};
    scene->mRootNode->mChildren[i] = node;
  }
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "glb2", file) != aiReturn_SUCCESS)
    throw InputError(file + ": cannot write the GLB output (" + std::string(exporter.GetErrorString()) + ")");
}

}  // namespace inertigrasp::apps
