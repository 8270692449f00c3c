#pragma once
// Building assimp scenes in memory, as no reader would make them (the importer boundary's tests
// and tests/fuzz/fuzz_assimp.cpp): nodes, channels, meshes with bones, metadata. The scene owns
// everything as assimp's destructors expect (new and new[]); `Scene` frees it, first undoing
// any cycle a test made in the node tree.
#include <assimp/material.h>
#include <assimp/scene.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace orient::test {

class Scene {
public:
    Scene() : s_(new aiScene) {
        s_->mRootNode = new aiNode("RootNode");
        nodes_.push_back(s_->mRootNode);
    }
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;
    ~Scene() {
        for (auto [parent, count] : cycles_) parent->mNumChildren = count;  // drop the looping child
        delete s_;
    }

    [[nodiscard]] const aiScene& get() const { return *s_; }
    [[nodiscard]] aiScene& get() { return *s_; }
    [[nodiscard]] aiNode* root() const { return s_->mRootNode; }

    // A node named `name` under `parent` (the root when null) with a translation and a rotation
    // (a unit quaternion w, x, y, z).
    aiNode* node(const std::string& name, aiNode* parent = nullptr, aiVector3D t = {}, aiQuaternion q = {}) {
        aiNode* n = new aiNode(name);
        n->mTransformation = aiMatrix4x4(aiVector3D(1, 1, 1), q, t);
        attach(parent ? parent : s_->mRootNode, n);
        nodes_.push_back(n);
        return n;
    }

    // Makes `child` (already in the tree) a child of `parent` too: a cycle or a shared node.
    void loop(aiNode* parent, aiNode* child) {
        cycles_.push_back({parent, parent->mNumChildren});
        attach(parent, child, false);
    }

    // A take with its channels.
    aiAnimation* take(const std::string& name, double ticks_per_second = 1) {
        aiAnimation* a = new aiAnimation;
        a->mName = aiString(name);
        a->mTicksPerSecond = ticks_per_second;
        grow(s_->mAnimations, s_->mNumAnimations, a);
        return a;
    }

    // A channel of `take` for node `name`, with rotation keys (time, quaternion), position and
    // scaling keys (time, vector).
    aiNodeAnim* channel(aiAnimation* take, const std::string& name,
                        const std::vector<std::pair<double, aiQuaternion>>& rotations,
                        const std::vector<std::pair<double, aiVector3D>>& positions = {},
                        const std::vector<std::pair<double, aiVector3D>>& scalings = {}) {
        aiNodeAnim* c = new aiNodeAnim;
        c->mNodeName = aiString(name);
        c->mNumRotationKeys = unsigned(rotations.size());
        c->mRotationKeys = rotations.empty() ? nullptr : new aiQuatKey[rotations.size()];
        for (std::size_t k = 0; k < rotations.size(); ++k)
            c->mRotationKeys[k] = aiQuatKey(rotations[k].first, rotations[k].second);
        c->mNumPositionKeys = unsigned(positions.size());
        c->mPositionKeys = positions.empty() ? nullptr : new aiVectorKey[positions.size()];
        for (std::size_t k = 0; k < positions.size(); ++k)
            c->mPositionKeys[k] = aiVectorKey(positions[k].first, positions[k].second);
        c->mNumScalingKeys = unsigned(scalings.size());
        c->mScalingKeys = scalings.empty() ? nullptr : new aiVectorKey[scalings.size()];
        for (std::size_t k = 0; k < scalings.size(); ++k)
            c->mScalingKeys[k] = aiVectorKey(scalings[k].first, scalings[k].second);
        grow(take->mChannels, take->mNumChannels, c);
        return c;
    }

    // A mesh on `holder` (the root when null) with bones named `bones`, each with its offset
    // matrix (mesh space → bone space at binding).
    aiMesh* mesh(const std::vector<std::pair<std::string, aiMatrix4x4>>& bones, aiNode* holder = nullptr) {
        aiMesh* m = new aiMesh;
        m->mNumBones = unsigned(bones.size());
        m->mBones = bones.empty() ? nullptr : new aiBone*[bones.size()];
        for (std::size_t b = 0; b < bones.size(); ++b) {
            m->mBones[b] = new aiBone;
            m->mBones[b]->mName = aiString(bones[b].first);
            m->mBones[b]->mOffsetMatrix = bones[b].second;
        }
        const unsigned index = s_->mNumMeshes;
        grow(s_->mMeshes, s_->mNumMeshes, m);
        aiNode* h = holder ? holder : s_->mRootNode;
        unsigned* meshes = new unsigned[h->mNumMeshes + 1];
        for (unsigned i = 0; i < h->mNumMeshes; ++i) meshes[i] = h->mMeshes[i];
        meshes[h->mNumMeshes] = index;
        delete[] h->mMeshes;
        h->mMeshes = meshes;
        ++h->mNumMeshes;
        return m;
    }

    // Scene metadata: a string or a number, as the FBX and Collada readers store them.
    void meta(const std::string& key, const std::string& value) { metadata().Add(key, aiString(value)); }
    void meta(const std::string& key, int value) { metadata().Add(key, int32_t(value)); }
    void meta(const std::string& key, float value) { metadata().Add(key, value); }
    void meta(const std::string& key, double value) { metadata().Add(key, value); }

    [[nodiscard]] const std::vector<aiNode*>& nodes() const { return nodes_; }

private:
    template <class P>
    static void grow(P**& array, unsigned& count, P* item) {
        P** bigger = new P*[count + 1];
        for (unsigned i = 0; i < count; ++i) bigger[i] = array[i];
        bigger[count] = item;
        delete[] array;
        array = bigger;
        ++count;
    }
    static void attach(aiNode* parent, aiNode* child, bool owned = true) {
        grow(parent->mChildren, parent->mNumChildren, child);
        if (owned) child->mParent = parent;
    }
    aiMetadata& metadata() {
        if (!s_->mMetaData) s_->mMetaData = new aiMetadata;
        return *s_->mMetaData;
    }

    aiScene* s_;
    std::vector<aiNode*> nodes_;
    std::vector<std::pair<aiNode*, unsigned>> cycles_;
};

}  // namespace orient::test
