// Integrity settings shared by results.h5 and checkpoint.h5, and the HDF5 error text.
// Every dataset is chunked with the Fletcher-32 filter (H5Dread then fails on a damaged
// chunk) and files use the 1.8 format or later, whose metadata blocks (superblock, object
// headers, group heaps and B-trees) carry checksums too; the 1.10 format adds them to the
// chunk indexes, but a 1.10 file whose writer was killed refuses to open ("already open for
// write", until h5clear): results.h5, written as the run goes, stays 1.8. Attributes are not
// covered by Fletcher-32: data held there also goes into a checksummed dataset (see the two files'
// layouts).
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <string>

namespace triax {

// A file-access property list for the 1.8 format, or 1.10 (files written whole and closed
// before anyone reads them: checkpoints). The caller closes it.
hid_t integrity_fapl(bool v110 = false);
// A dataset-creation property list: chunked along the first dimension (`rows` rows of
// `row_bytes` bytes, chunks of about 256 KiB), Fletcher-32 (caller closes it).
hid_t checksummed_dcpl(int rank, const unsigned long long* dims, size_t row_bytes);
// The messages of the current HDF5 error stack, innermost last, "; "-separated
// (e.g. "... data error detected by Fletcher32 checksum"); empty if none.
std::string hdf5_error_stack();
// True if the error stack says a checksum failed (a damaged file).
bool hdf5_checksum_failed(const std::string& stack);
// Empty if the storage the file claims for dataset `d` fits `data_bytes` of data (its
// chunks hold at most the data plus one chunk of padding and a few checksum bytes each);
// else why not. Call it before H5Dread on an untrusted file: libhdf5 1.10 allocates what a
// damaged chunk index or layout claims (4 GB, found by fuzz_results) before it tests any
// checksum.
std::string implausible_storage(hid_t d, double data_bytes);

}  // namespace triax
