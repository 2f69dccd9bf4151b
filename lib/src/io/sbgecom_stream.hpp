#pragma once
// One message of an sbgECom binary log (docs/formats.md, configs/formats/sbgecom-binary.json)
// as a stream of samples: each message of the format reads the file with its own frame reader,
// so the merge onto one time base needs no buffer of frames, whatever the file's length.
#include <memory>
#include <string>
#include <vector>

#include "sample_stream.hpp"
#include "sbgecom_frames.hpp"
#include "sbgecom_messages.hpp"

namespace wavedir::io::detail {

class SbgMessageStream : public SampleStream {
 public:
  // `message`: a name of sbgecom_messages(). `strictly_increasing` as for SourceStream. The
  // streams of one file share `reported`: the first to reach the end of the file (having seen
  // every frame) says how many frames it read and how many were damaged, once.
  // `time_offset_s` is added to every time (0, or sbgecom_utc_offset's).
  SbgMessageStream(const std::string& path, const std::string& message, bool strictly_increasing, std::shared_ptr<bool> reported,
                   double time_offset_s);

  const std::vector<std::string>& outputs() const override { return outputs_; }
  const std::string& path() const override { return frames_.path(); }
  bool read(Sample& sample) override;

 private:
  void report_counts() const;

  SbgFrameReader frames_;
  const SbgMessage& message_;
  std::vector<std::string> outputs_;
  bool strictly_increasing_;
  std::shared_ptr<bool> reported_;
  double time_offset_s_;
  bool have_time_ = false;
  double last_raw_ = 0.0, wraps_ = 0.0, last_time_ = 0.0;
  std::int64_t frame_number_ = 0, short_payloads_ = 0, samples_ = 0;  // frames seen, of this message too short, read
};

// UTC minus the device's clock (s) at the first UTC_TIME message (id 2) whose UTC status
// ((clock status >> 6) & 0xF) is 2, valid with its leap seconds; the device clock there unwrapped
// over every frame before it. DataError naming the file when there is none.
double sbgecom_utc_offset(const std::string& path);

}  // namespace wavedir::io::detail
