// Attributes carry no checksum: each group of results.h5 that holds some (/config,
// /summary, a snapshot, a fabric) gets a dataset "attributes_fnv1a" with a 64-bit FNV-1a
// digest (engine/state_hash.hpp's) of its attributes and those of its datasets (by name,
// values as read), checked on read. The dataset itself is Fletcher-32 checksummed.
#pragma once
#include <cstdint>

#include "app/formats/hdf5/file.hpp"

namespace triax::results {

constexpr const char* kDigestName = "attributes_fnv1a";

uint64_t attributes_digest(const h5::Group& g);
// Writes (or rewrites) g's digest dataset; call it once every attribute is written.
void put_digest(h5::Group& g);
// Checks g's digest if it has one (files from before digests have none); throws
// h5::Damaged naming the group when it does not match.
void check_digest(const h5::Group& g);

}  // namespace triax::results
