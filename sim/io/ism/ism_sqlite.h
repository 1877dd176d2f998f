#pragma once
// Import of the original ASR sqlite files (docs/original-system.md, Recording format): the learnt
// ISM trees (model_patterns, model_objects, model_votes) and the recorded demonstrations
// (recorded_*). Files are opened read-only and checked (PRAGMA quick_check) before anything is
// read.

#include <stdexcept>
#include <string>
#include <vector>

#include "core/ism/ism_model.h"

namespace asr::sim {

// A file that is missing, not a sqlite database, corrupt, lacks a table, holds an invalid row, or
// lacks a requested scene. The message names the file and, where relevant, table and row id.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The ISM trees stored in a file. The tree is rebuilt from the vote rows alone: a member whose
// type is a model_patterns name is a child ISM; roots are ISMs that are nobody's child (names are
// not inspected for "_sub"); the reference member is the one whose votes all have radius ~0 and
// identity qw2..qz2. Members are ordered by their first vote row, votes by row id. With
// `only_scene`, only that root's tree is returned (RecordingError listing the roots if absent).
// Each tree holds its root at index 0 and the other ISMs in breadth-first order.
ism::SceneModelSet loadIsmModels(const std::string& sqlite_path,
                                 const std::string& only_scene = "");

// The recorded demonstrations, one per recorded_patterns row (ascending id). Time steps are the
// scene's recorded_sets in ascending id order; sets without poses are dropped (as the original
// learner does), so time step t matches model_votes.trackIndex t. Poses are joined through
// recorded_poses.objectId / setId; quaternions are read as w, x, y, z and normalised. Object
// types and instance ids are interned into the given tables (e.g. a SceneModelSet's, so that ids
// agree with the models). Poses are taken as recorded: the shipped recordings are already
// rotation-invariance normalised (ism::normalizeRotationInvariant is not applied).
std::vector<ism::Demonstration> loadRecordings(const std::string& sqlite_path,
                                               std::vector<std::string>& type_names,
                                               std::vector<std::string>& instance_ids);

}  // namespace asr::sim
