// A Velodyne packet capture as a Recording: one frame per rotation. Opening reads every record once, keeping
// only each frame's first byte offset and the evidence that tells the model; read(i) seeks there and decodes
// that frame's packets alone. pcapng works the same way: libpcap reads it block by block from the same FILE.
#include <pcap/pcap.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/io/detail/file_bytes.hpp"
#include "core/io/recordings/recording_formats.hpp"
#include "core/io/recordings/velodyne_packets.hpp"

namespace canyon::io_detail {
namespace {

namespace fs = std::filesystem;

constexpr uint16_t kDataPort = 2368;
constexpr uint32_t kHourUs = 3600000000u;
constexpr std::size_t kEvidencePackets = 2000;  // the packets that tell model and return mode apart
constexpr uint32_t kMaxPacketGapUs = 10000;      // longer gaps (lost packets) say nothing about the packet period

struct PcapCloser {
  void operator()(pcap_t* p) const { pcap_close(p); }
};
using Capture = std::unique_ptr<pcap_t, PcapCloser>;

Capture open_capture(const fs::path& path) {
  char error[PCAP_ERRBUF_SIZE] = "";
  pcap_t* p = pcap_open_offline(path.c_str(), error);
  if (p == nullptr) throw_file_error(path, std::string("not a packet capture libpcap reads (") + error + ")");
  Capture capture(p);
  const int link = pcap_datalink(p);
  if (link != DLT_EN10MB && link != DLT_LINUX_SLL && link != DLT_LINUX_SLL2) {
    throw_file_error(path, std::string("link type ") + std::to_string(link) + " (" +
                               (pcap_datalink_val_to_name(link) ? pcap_datalink_val_to_name(link) : "unknown") +
                               "); canyon reads Ethernet and Linux cooked captures");
  }
  if (pcap_file(p) == nullptr) throw_file_error(path, "libpcap gives no file position to index the frames by");
  return capture;
}

uint16_t be16(const uint8_t* p) { return uint16_t((p[0] << 8) | p[1]); }

enum class Kind { kData, kMalformed, kOther };

// A data packet is UDP over IPv4 to port 2368 with a 1206-byte payload of 12 flagged blocks; other traffic to
// that port is malformed, everything else (position packets on 8308 among it) is other.
Kind classify(int link, const pcap_pkthdr& header, const uint8_t* frame, VelodynePacket& packet) {
  const std::size_t n = header.caplen;
  std::size_t ip = 0;
  uint16_t ether_type = 0;
  if (link == DLT_EN10MB) {
    ip = 14;
    if (n < ip) return Kind::kOther;
    ether_type = be16(frame + 12);
    while ((ether_type == 0x8100 || ether_type == 0x88A8) && n >= ip + 4) {  // VLAN tags
      ether_type = be16(frame + ip + 2);
      ip += 4;
    }
  } else {
    ip = link == DLT_LINUX_SLL ? 16 : 20;
    if (n < ip) return Kind::kOther;
    ether_type = be16(frame + (link == DLT_LINUX_SLL ? 14 : 0));
  }
  if (ether_type != 0x0800 || n < ip + 20 || (frame[ip] >> 4) != 4) return Kind::kOther;
  const std::size_t udp = ip + std::size_t(frame[ip] & 0x0F) * 4;
  const bool fragment = (be16(frame + ip + 6) & 0x3FFF) != 0;
  if (frame[ip + 9] != 17 || fragment || n < udp + 8 || be16(frame + udp + 2) != kDataPort) return Kind::kOther;
  if (be16(frame + udp + 4) != 8 + kVelodynePacketBytes || n < udp + 8 + kVelodynePacketBytes) return Kind::kMalformed;
  return parse_velodyne_packet(frame + udp + 8, packet) ? Kind::kData : Kind::kMalformed;
}

uint32_t since(uint32_t earlier_us, uint32_t later_us) { return (later_us + kHourUs - earlier_us) % kHourUs; }

std::string fixed(double v, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

std::string hex_byte(uint8_t v) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", unsigned(v));
  return text;
}

std::string normalized_model_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (c != '-' && c != '_' && c != ' ') out += char(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// A block of the capture: packet (counted among data packets) and block within it.
struct Position {
  std::size_t packet = 0;
  int block = 0;
};

struct Frame {
  long offset = 0;  // of the record holding the frame's first packet
  Position begin, end;  // end exclusive
  uint32_t device_us = 0;  // the first packet's timestamp
  double host_s = 0;       // and its record time, the frame's stamp
};

// What the first packets say about the sensor.
struct Evidence {
  std::vector<uint32_t> periods_us;  // between consecutive packets
  std::size_t packets = 0, dual_layout = 0;
  std::size_t pairs = 0, similar_pairs = 0;  // firings j and j+16 of a block, both with a return

  void add(const VelodynePacket& p, const VelodynePacket* previous) {
    if (previous != nullptr) {
      const uint32_t dt = since(previous->timestamp_us, p.timestamp_us);
      if (dt > 0 && dt < kMaxPacketGapUs) periods_us.push_back(dt);
    }
    ++packets;
    dual_layout += has_dual_layout(p);
    for (int b = 0; b < kVelodyneBlocks; ++b) {
      for (int j = 0; j < 16; ++j) {
        const int a = p.distance[b][j], c = p.distance[b][j + 16];
        if (a == 0 || c == 0) continue;
        ++pairs;
        similar_pairs += std::abs(a - c) * 100 <= 3 * std::max(a, c);  // within 3%: the same laser again
      }
    }
  }
  bool dual() const { return 2 * dual_layout > packets; }
  double period_us() const {
    if (periods_us.empty()) return 0;
    std::vector<uint32_t> v = periods_us;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  double similar_fraction() const { return pairs == 0 ? 0 : double(similar_pairs) / double(pairs); }
};

class VelodynePcap final : public Recording {
 public:
  VelodynePcap(const fs::path& path, const RecordingOptions& options) : Recording(path), capture_(open_capture(path)) {
    if (!std::isfinite(options.cut_azimuth_deg) || options.cut_azimuth_deg < 0 || options.cut_azimuth_deg >= 360) {
      throw_file_error(path, "cut azimuth " + std::to_string(options.cut_azimuth_deg) + " deg is not in [0, 360)");
    }
    cut_cdeg_ = int(std::lround(options.cut_azimuth_deg * 100)) % 36000;
    index();
    choose_model(options.velodyne_model);
    make_frames();
    decoder_ = std::make_unique<VelodyneDecoder>(*model_, dual_);
    ScanReadReport report;
    points_first_ = read_frame(0, report).size();
  }

  std::string frame_name(std::size_t i) const override { return path_.string() + ", frame " + std::to_string(i); }

  RecordingSummary summary() const override {
    RecordingSummary s;
    s.format = "Velodyne pcap";
    std::error_code ec;
    s.bytes = fs::file_size(path_, ec);
    TopicSummary t{"velodyne", std::string(model_->name), size(), stamps_.front(), stamps_.back(), "x y z intensity ring time", points_first_};
    s.topics.push_back(t);
    s.notes = notes_;
    s.notes.insert(s.notes.end(), warnings_.begin(), warnings_.end());
    return s;
  }

 protected:
  PointCloud read_frame(std::size_t i, ScanReadReport&) const override {
    const Frame& f = frames_[i];
    const std::size_t last = f.end.block == 0 ? f.end.packet - 1 : f.end.packet;
    PointCloud cloud;
    const std::size_t most = (last - f.begin.packet + 1) * kVelodyneBlocks * kVelodyneChannels;
    cloud.points.reserve(most);
    cloud.intensity.reserve(most);
    cloud.ring.reserve(most);
    cloud.time.reserve(most);
    if (std::fseek(pcap_file(capture_.get()), f.offset, SEEK_SET) != 0) {
      throw_file_error(frame_name(i), "cannot seek to byte " + std::to_string(f.offset));
    }
    const int link = pcap_datalink(capture_.get());
    VelodynePacket packet;
    pcap_pkthdr* header = nullptr;
    const u_char* data = nullptr;
    for (std::size_t k = f.begin.packet; k <= last;) {
      if (pcap_next_ex(capture_.get(), &header, &data) != 1) {
        throw_file_error(frame_name(i), "the capture ends before the frame's packet " + std::to_string(k) +
                                            " (has the file changed since it was opened?)");
      }
      if (classify(link, *header, data, packet) != Kind::kData) continue;
      const int first = k == f.begin.packet ? f.begin.block : 0;
      const int end = k == f.end.packet ? f.end.block : kVelodyneBlocks;
      decoder_->decode(packet, first, end, since(f.device_us, packet.timestamp_us) * 1e-6, cloud);
      ++k;
    }
    return cloud;
  }

 private:
  // One pass over the records: where the rotations begin, and the evidence for the model.
  void index() {
    pcap_t* p = capture_.get();
    const int link = pcap_datalink(p);
    VelodynePacket packet{}, previous{};
    int previous_azimuth = -1;
    for (;;) {
      const long offset = std::ftell(pcap_file(p));
      pcap_pkthdr* header = nullptr;
      const u_char* data = nullptr;
      const int rc = pcap_next_ex(p, &header, &data);
      if (rc == PCAP_ERROR_BREAK) break;
      if (rc != 1) {
        warnings_.push_back("file " + path_.string() + ": the record at byte " + std::to_string(offset) +
                            " is cut off or corrupt (libpcap: " + pcap_geterr(p) + "): kept the frames before it");
        break;
      }
      const Kind kind = classify(link, *header, data, packet);
      if (kind != Kind::kData) {
        ++(kind == Kind::kMalformed ? malformed_ : other_);
        continue;
      }
      const double host_s = double(header->ts.tv_sec) + 1e-6 * double(header->ts.tv_usec);
      if (packets_ == 0) {
        first_ = {offset, {0, 0}, {}, packet.timestamp_us, host_s};
        factory_ = packet;
      }
      changed_factory_ += packet.return_mode != factory_.return_mode || packet.product_id != factory_.product_id;
      if (packets_ < kEvidencePackets) evidence_.add(packet, packets_ == 0 ? nullptr : &previous);
      if (packets_ > 0) {
        const uint32_t dt = since(previous.timestamp_us, packet.timestamp_us);
        if (dt > 0 && dt < kMaxPacketGapUs) {
          turned_cdeg_ += (packet.azimuth[0] - previous.azimuth[0] + 36000) % 36000;
          turned_us_ += dt;
        }
      }
      // A rotation starts where the azimuth, counted from the cut, drops by more than half a turn.
      for (int b = 0; b < kVelodyneBlocks; ++b) {
        const int azimuth = (packet.azimuth[b] - cut_cdeg_ + 36000) % 36000;
        if (previous_azimuth - azimuth > 18000) wraps_.push_back({offset, {packets_, b}, {}, packet.timestamp_us, host_s});
        previous_azimuth = azimuth;
      }
      previous = packet;
      ++packets_;
    }
    if (packets_ == 0) {
      throw_file_error(path_, "no Velodyne data packets (UDP to port " + std::to_string(kDataPort) + ", " +
                                  std::to_string(kVelodynePacketBytes) + "-byte payload) among its " +
                                  std::to_string(other_ + malformed_) + " records" +
                                  (warnings_.empty() ? "" : "; " + warnings_.back()));
    }
  }

  void choose_model(const std::string& asked) {
    dual_ = evidence_.dual();
    const double period = evidence_.period_us();
    const double block_us = period / (dual_ ? kVelodyneBlocks / 2 : kVelodyneBlocks);
    const VelodyneModel* by_timing = nullptr;
    for (VelodyneModelId id : {VelodyneModelId::kHdl32e, VelodyneModelId::kVlp16, VelodyneModelId::kVlp32c}) {
      const VelodyneModel& m = velodyne_model(id);
      if (std::abs(block_us - m.block_us) < 0.05 * m.block_us) by_timing = &m;
    }
    const bool pairs_repeat = evidence_.pairs >= 50 && evidence_.similar_fraction() > 0.5;
    const VelodyneModel* detected = by_timing;
    if (detected == nullptr && pairs_repeat) detected = &velodyne_model(VelodyneModelId::kVlp16);
    if (detected == nullptr) detected = velodyne_model_by_product(factory_.product_id);
    const std::string evidence =
        "packet period " + fixed(period, 0) + " us = " + (dual_ ? "6 block pairs" : "12 blocks") + " of " +
        fixed(block_us, 1) + " us; firings j and j+16 of a block agree in " +
        fixed(100 * evidence_.similar_fraction(), 0) + "% of blocks";
    const std::string factory = "factory bytes: return mode " + hex_byte(factory_.return_mode) + ", product " +
                                describe_product_id(factory_.product_id);
    if (!asked.empty()) {
      model_ = velodyne_model_by_option(normalized_model_name(asked));
      if (model_ == nullptr) throw_file_error(path_, "unknown Velodyne model " + asked + " (hdl32e, vlp16 or vlp32c)");
      notes_.push_back(factory + "; decoded as " + std::string(model_->name) + " as asked; the data (" + evidence +
                       ") says " + (detected ? std::string(detected->name) : "no model canyon knows"));
    } else if (detected != nullptr) {
      model_ = detected;
      const bool same = model_->product_id == factory_.product_id;
      notes_.push_back(factory + "; decoded as " + std::string(model_->name) + ", detected from the data (" + evidence +
                       ")" + (same ? ", as the product byte says" : ", not the product byte"));
    } else {
      throw_file_error(path_, "cannot tell the Velodyne model (" + factory + "; " + evidence +
                                  "): name it (hdl32e, vlp16 or vlp32c)");
    }
    if (changed_factory_ > 0) notes_.push_back(std::to_string(changed_factory_) + " packets carry other factory bytes");
    const uint8_t mode = factory_.return_mode;
    std::string returns = dual_ ? "dual (last and strongest; a strongest equal to the last is dropped)"
                                : mode == kReturnLast ? "last" : "strongest";
    if ((mode == kReturnDual) != dual_ || (mode != kReturnDual && mode != kReturnLast && mode != kReturnStrongest)) {
      returns += ", by the block layout (the factory byte says " + hex_byte(mode) + ")";
    }
    notes_.push_back("return mode: " + returns);
    notes_.push_back(std::to_string(packets_) + " Velodyne data packets; skipped " + std::to_string(other_) +
                     " other records (not UDP to port 2368) and " + std::to_string(malformed_) +
                     " malformed (port 2368 but not 12 flagged blocks in 1206 bytes)");
    if (turned_us_ > 0) {
      notes_.push_back("rotation rate " + fixed(turned_cdeg_ / 36000.0 / (turned_us_ * 1e-6), 2) + " Hz");
    }
    notes_.push_back("points kept at " + fixed(kVelodyneMinRangeM, 1) + " m <= range <= " +
                     fixed(model_->max_range_m, 0) + " m (the data sheet's maximum)");
  }

  // Complete rotations when there are any, else the partial segments between the wraps.
  void make_frames() {
    const Position end{packets_, 0};
    const auto blocks = [](Position a, Position b) { return (b.packet - a.packet) * kVelodyneBlocks + b.block - a.block; };
    const auto seconds = [&](std::size_t n) { return fixed(double(n / (dual_ ? 2 : 1)) * model_->block_us * 1e-6, 3); };
    const std::string cut = "cut at azimuth " + fixed(cut_cdeg_ / 100.0, 2) + " deg";
    if (wraps_.size() >= 2) {
      for (std::size_t k = 0; k + 1 < wraps_.size(); ++k) {
        frames_.push_back(wraps_[k]);
        frames_.back().end = wraps_[k + 1].begin;
      }
      const std::size_t before = blocks({0, 0}, wraps_.front().begin), after = blocks(wraps_.back().begin, end);
      notes_.push_back(std::to_string(frames_.size()) + " complete rotations, " + cut +
                       "; dropped the partial rotations before the first (" + std::to_string(before) + " blocks, " +
                       seconds(before) + " s) and after the last (" + std::to_string(after) + " blocks, " +
                       seconds(after) + " s)");
    } else {
      frames_.push_back(first_);
      for (const Frame& wrap : wraps_) {
        frames_.back().end = wrap.begin;
        frames_.push_back(wrap);
      }
      frames_.back().end = end;
      notes_.push_back("no complete rotation (" + cut + "): the frames are the " + std::to_string(frames_.size()) +
                       " partial segments, " + std::to_string(blocks({0, 0}, end)) + " blocks in all");
    }
    std::size_t reordered = 0;
    for (const Frame& f : frames_) {
      reordered += !stamps_.empty() && f.host_s < stamps_.back();
      stamps_.push_back(stamps_.empty() ? f.host_s : std::max(f.host_s, stamps_.back()));
    }
    if (reordered > 0) notes_.push_back(std::to_string(reordered) + " frame stamps raised to the previous frame's");
  }

  Capture capture_;
  int cut_cdeg_ = 0;
  std::size_t packets_ = 0, other_ = 0, malformed_ = 0, changed_factory_ = 0;
  double turned_cdeg_ = 0, turned_us_ = 0;  // azimuth swept and device time between consecutive packets
  VelodynePacket factory_{};               // the first data packet: its factory bytes
  Evidence evidence_;
  Frame first_;
  std::vector<Frame> wraps_;
  const VelodyneModel* model_ = nullptr;
  bool dual_ = false;
  std::vector<Frame> frames_;
  std::vector<std::string> notes_;
  std::unique_ptr<VelodyneDecoder> decoder_;
  std::size_t points_first_ = 0;
};

}  // namespace

std::unique_ptr<Recording> open_velodyne_pcap(const fs::path& path, const RecordingOptions& options) {
  return std::make_unique<VelodynePcap>(path, options);
}

RecordingSummary inspect_velodyne_pcap(const fs::path& path) { return VelodynePcap(path, {}).summary(); }

}  // namespace canyon::io_detail
