#include "app/comparison_json.h"

#include <toml++/toml.h>

#include <sstream>

#include "app/output_file.h"

namespace msd::app {

std::string ComparisonJson(const render::SoundComparison& c, const render::SoundCompareOptions& o) {
  const render::CompareResult& m = c.metric;
  const render::Spectrogram& s = c.reference.front();
  toml::table root;
  root.insert("result", c.same ? "same" : "differs");
  root.insert("mean_db", m.meanAbsDb);
  root.insert("tolerance_db", c.tolerance.meanAbsDb);
  root.insert("worst_frame_db", m.worstFrameLsd);
  root.insert("worst_frame_seconds", c.worstSeconds);
  root.insert("worst_frame_channel", m.worstChannel + 1);
  root.insert("frame_tolerance_db", c.tolerance.worstFrameLsd);
  root.insert("largest_bin_db", m.largestDb);
  root.insert("largest_bin_hz", c.largestHz);
  root.insert("largest_bin_seconds", m.largestFrame >= 0 ? s.FrameSeconds(m.largestFrame) : 0.0);
  root.insert("largest_bin_channel", m.largestChannel + 1);
  root.insert("active_cells", static_cast<std::int64_t>(m.activeCells));
  root.insert("active_range_db", c.tolerance.activeRangeDb);
  root.insert("lengths_differ", c.lengthsDiffer);
  root.insert("reference_frames", static_cast<std::int64_t>(c.referenceFrames));
  root.insert("candidate_frames", static_cast<std::int64_t>(c.candidateFrames));
  root.insert("channels", c.channels);
  root.insert("sample_rate", c.sampleRate);
  root.insert("fft", o.fftSize);
  root.insert("hop", o.hop);
  root.insert("max_hz", s.BinFrequency(s.bins() - 1));
  toml::array seconds;
  for (const render::DeviationSpan& d : c.perSecond)
    seconds.push_back(toml::table{{"from_seconds", d.lo},
                                  {"to_seconds", d.hi},
                                  {"worst_frame_db", d.worstFrameDb},
                                  {"largest_bin_db", d.largestDb}});
  root.insert("per_second", std::move(seconds));
  toml::array octaves;
  for (const render::DeviationSpan& d : c.perOctave)
    octaves.push_back(toml::table{{"from_hz", d.lo},
                                  {"to_hz", d.hi},
                                  {"mean_db", d.meanDb},
                                  {"largest_bin_db", d.largestDb}});
  root.insert("per_octave", std::move(octaves));
  // Each channel on its own (1-based, as the worst/largest channels above).
  toml::array channels;
  for (std::size_t k = 0; k < c.perChannel.size(); ++k) {
    const render::CompareResult& r = c.perChannel[k];
    channels.push_back(toml::table{{"channel", static_cast<std::int64_t>(k + 1)},
                                   {"result", r.passed ? "same" : "differs"},
                                   {"mean_db", r.meanAbsDb},
                                   {"worst_frame_db", r.worstFrameLsd},
                                   {"largest_bin_db", r.largestDb},
                                   {"active_cells", static_cast<std::int64_t>(r.activeCells)}});
  }
  root.insert("per_channel", std::move(channels));
  toml::array differing;
  for (int k : c.DifferingChannels()) differing.push_back(k + 1);
  root.insert("channels_differing", std::move(differing));
  std::ostringstream out;
  out << toml::json_formatter{root} << "\n";
  return out.str();
}

void WriteComparisonJson(const std::string& path, const render::SoundComparison& comparison,
                         const render::SoundCompareOptions& options) {
  OutputFile out(path);
  const std::string text = ComparisonJson(comparison, options);
  std::fputs(text.c_str(), out.get());
  out.Commit();
}

}  // namespace msd::app
