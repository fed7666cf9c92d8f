#include "core/io/recordings/ros2_bag.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

#include "core/io/detail/file_bytes.hpp"
#include "core/types/error.hpp"

namespace canyon::io_detail {
namespace {

// One call of a streaming decoder: consumes up to in_size bytes and fills up to out_size, both updated to
// what it did. Returns the decoder's "frame complete" (true) or an error (through `problem`).
using DecodeStep =
    std::function<bool(const char* in, std::size_t& in_size, char* out, std::size_t& out_size, std::string& problem)>;

std::string run_stream(const DecodeStep& step, const char* name, std::string_view in, std::size_t expected, bool cut,
                       std::string& out) {
  out.resize(expected != 0 ? expected : std::max<std::size_t>(4 * in.size(), 1 << 16));
  std::size_t in_pos = 0, out_pos = 0;
  for (;;) {
    std::size_t in_size = in.size() - in_pos, out_size = out.size() - out_pos;
    std::string problem;
    const bool done = step(in.data() + in_pos, in_size, out.data() + out_pos, out_size, problem);
    if (!problem.empty()) return std::string("corrupt ") + name + " data: " + problem;
    in_pos += in_size;
    out_pos += out_size;
    if (done && in_pos == in.size()) break;
    if (in_size != 0 || out_size != 0) continue;
    if (out_pos < out.size()) {  // no progress with room left: the input ended mid-frame
      if (cut) break;
      return std::string(name) + " data ends mid-frame";
    }
    if (expected != 0) {
      return std::string(name) + " data decompresses to more than " + std::to_string(expected) + " bytes";
    }
    out.resize(2 * out.size());
  }
  out.resize(out_pos);
  if (!cut && expected != 0 && out_pos != expected) {
    return std::string(name) + " data decompresses to " + std::to_string(out_pos) + " bytes, not " +
           std::to_string(expected);
  }
  return "";
}

std::string decompress_zstd(std::string_view in, std::size_t expected, bool cut, std::string& out) {
  const std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> ctx(ZSTD_createDCtx(), &ZSTD_freeDCtx);
  const unsigned long long stated = ZSTD_getFrameContentSize(in.data(), in.size());
  // A size stated by the frame itself is trusted up to 1 GiB; beyond that the output grows as it is decoded.
  const std::size_t size = expected != 0 ? expected : (stated <= (1ull << 30) ? std::size_t(stated) : 0);
  if (!cut && size != 0) {  // the whole frame and its size: one pass, no stream buffer
    out.resize(size);
    const std::size_t got = ZSTD_decompressDCtx(ctx.get(), out.data(), out.size(), in.data(), in.size());
    if (ZSTD_isError(got)) return std::string("corrupt zstd data: ") + ZSTD_getErrorName(got);
    if (got != size) return "zstd data decompresses to " + std::to_string(got) + " bytes, not " + std::to_string(size);
    return "";
  }
  const DecodeStep step = [&](const char* src, std::size_t& src_size, char* dst, std::size_t& dst_size,
                              std::string& problem) {
    ZSTD_inBuffer i{src, src_size, 0};
    ZSTD_outBuffer o{dst, dst_size, 0};
    const std::size_t r = ZSTD_decompressStream(ctx.get(), &o, &i);
    src_size = i.pos;
    dst_size = o.pos;
    if (ZSTD_isError(r)) problem = ZSTD_getErrorName(r);
    return r == 0;
  };
  return run_stream(step, "zstd", in, expected, cut, out);
}

std::string decompress_lz4(std::string_view in, std::size_t expected, bool cut, std::string& out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) return "cannot start an LZ4 decoder";
  const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(raw, &LZ4F_freeDecompressionContext);
  const DecodeStep step = [&](const char* src, std::size_t& src_size, char* dst, std::size_t& dst_size,
                              std::string& problem) {
    const std::size_t r = LZ4F_decompress(ctx.get(), dst, &dst_size, src, &src_size, nullptr);
    if (LZ4F_isError(r)) problem = LZ4F_getErrorName(r);
    return r == 0;
  };
  return run_stream(step, "lz4", in, expected, cut, out);
}

}  // namespace

std::string decompress(const std::string& compression, std::string_view in, std::size_t expected, bool cut,
                       std::string& out) {
  if (compression == "zstd") return decompress_zstd(in, expected, cut, out);
  if (compression == "lz4") return decompress_lz4(in, expected, cut, out);
  return "unknown compression '" + compression + "' (canyon reads zstd and lz4)";
}

void describe_first_message(const std::function<std::string_view()>& payload, const std::string& where,
                            TopicSummary& topic, std::vector<std::string>& notes) {
  try {
    const PointCloud2Msg msg = parse_cdr_pointcloud2(payload(), where);
    topic.fields = describe_fields(msg);
    topic.points_first = std::size_t{msg.width} * msg.height;
  } catch (const InputError& e) {
    notes.push_back(e.what());
  }
}

void append_stamp(std::vector<double>& stamps, double stamp, const std::string& where) {
  if (!stamps.empty() && stamp < stamps.back()) {
    throw_file_error(where, "header stamp " + std::to_string(stamp) + " before the previous message's " +
                                std::to_string(stamps.back()) + " (use the record times: --record-stamps)");
  }
  stamps.push_back(stamp);
}

}  // namespace canyon::io_detail
