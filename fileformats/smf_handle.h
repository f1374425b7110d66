#pragma once
// libsmf's smf_t owned by a std::unique_ptr (fileformats/midi_file.cpp reads, midi_writer.cpp
// writes).

#include <smf.h>

#include <memory>

namespace msd::render {

struct SmfDeleter {
  void operator()(smf_t* smf) const { smf_delete(smf); }
};

}  // namespace msd::render
