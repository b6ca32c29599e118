// The viewer's messages: every malformed or out-of-bounds client message is
// refused with a one-line reason, valid ones change exactly what they say,
// and the server's messages are JSON a page can read.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "serve/protocol.h"
#include "serve/steering.h"

namespace volren {
namespace {

const std::vector<std::string> kPresets = {"default", "ct-bone", "grey-ramp"};

std::string refusal(const std::string& text) {
  try {
    parse_client_message(text, kPresets);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "";
}

TEST(ViewerProtocol, ParsesAViewRequest) {
  const ClientMessage m =
      parse_client_message(R"({"type":"view","azimuth":-30,"elevation":12.5,"zoom":2,"interacting":true})", kPresets);
  const auto& v = std::get<ViewRequest>(m);
  EXPECT_EQ(v.azimuth, -30);
  EXPECT_EQ(v.elevation, 12.5);
  EXPECT_EQ(v.zoom, 2);
  EXPECT_TRUE(v.interacting);
  const ViewState s = apply_request(ViewState{}, m);
  EXPECT_EQ(s.azimuth, 330);  // reduced to [0, 360)
  EXPECT_EQ(s.elevation, 12.5);
}

TEST(ViewerProtocol, SettingsChangeOnlyWhatTheyName) {
  ViewState s;
  s.slices_per_voxel = 2;
  s = apply_request(s, parse_client_message(R"({"type":"settings","preset":"grey-ramp"})", kPresets));
  EXPECT_EQ(s.preset, 2);
  EXPECT_EQ(s.slices_per_voxel, 2);
  EXPECT_EQ(s.target, Target::rgba32f);
  s = apply_request(s, parse_client_message(R"({"type":"settings","target":"rgba8","slices_per_voxel":0.125})", kPresets));
  EXPECT_EQ(s.preset, 2);
  EXPECT_EQ(s.target, Target::rgba8);
  EXPECT_EQ(s.slices_per_voxel, 0.125);
}

TEST(ViewerProtocol, BoundsAreInclusive) {
  EXPECT_EQ(refusal(R"({"type":"view","azimuth":1e6,"elevation":-90,"zoom":0.05,"interacting":false})"), "");
  EXPECT_EQ(refusal(R"({"type":"view","azimuth":-1e6,"elevation":90,"zoom":20,"interacting":false})"), "");
  EXPECT_EQ(refusal(R"({"type":"settings","slices_per_voxel":8})"), "");
}

TEST(ViewerProtocol, RefusesMalformedMessages) {
  const struct {
    const char* text;
    const char* reason;  // a part of the refusal
  } cases[] = {
      {"", "not JSON"},
      {"{", "not JSON"},
      {"nul", "not JSON"},
      {R"({"type":"view"} trailing)", "not JSON"},
      {"42", "expected a JSON object"},
      {R"(["view"])", "expected a JSON object"},
      {R"({"azimuth":1})", "type"},
      {R"({"type":7})", "type"},
      {R"({"type":"quit"})", "unknown type 'quit'"},
      {R"({"type":"view","azimuth":1,"elevation":2,"zoom":1})", "missing field 'interacting'"},
      {R"({"type":"view","azimuth":1,"elevation":2,"zoom":1,"interacting":true,"fov":9})", "unknown field 'fov'"},
      {R"({"type":"view","azimuth":"1","elevation":2,"zoom":1,"interacting":true})", "azimuth: expected a number"},
      {R"({"type":"view","azimuth":null,"elevation":2,"zoom":1,"interacting":true})", "azimuth: expected a number"},
      {R"({"type":"view","azimuth":true,"elevation":2,"zoom":1,"interacting":true})", "azimuth: expected a number"},
      {R"({"type":"view","azimuth":1,"elevation":2,"zoom":1,"interacting":"yes"})", "interacting"},
      {R"({"type":"view","azimuth":1,"elevation":90.0001,"zoom":1,"interacting":true})", "elevation"},
      {R"({"type":"view","azimuth":1,"elevation":0,"zoom":0,"interacting":true})", "zoom"},
      {R"({"type":"view","azimuth":1,"elevation":0,"zoom":-1,"interacting":true})", "zoom"},
      {R"({"type":"view","azimuth":1e7,"elevation":0,"zoom":1,"interacting":true})", "azimuth"},
      {R"({"type":"view","azimuth":1e999,"elevation":0,"zoom":1,"interacting":true})", "not JSON"},  // overflows
      {R"({"type":"settings"})", "give preset"},
      {R"({"type":"settings","preset":"CT-BONE"})", "preset: unknown"},
      {R"({"type":"settings","preset":1})", "preset: expected a string"},
      {R"({"type":"settings","target":"rgba64"})", "target: unknown"},
      {R"({"type":"settings","slices_per_voxel":0.1})", "slices_per_voxel"},
      {R"({"type":"settings","slices_per_voxel":65})", "slices_per_voxel"},
      {R"({"type":"settings","lighting":true})", "unknown field 'lighting'"},
  };
  for (const auto& c : cases) {
    const std::string why = refusal(c.text);
    EXPECT_NE(why.find(c.reason), std::string::npos) << c.text << " -> '" << why << "'";
    EXPECT_EQ(why.find('\n'), std::string::npos) << c.text;
    EXPECT_LE(why.size(), 123u) << c.text;  // fits a WebSocket close reason
  }
}

TEST(ViewerProtocol, RefusesOversizedMessagesBeforeParsing) {
  const std::string padded = R"({"type":"settings","preset":")" + std::string(2000, 'x') + R"("})";
  EXPECT_NE(refusal(padded).find("at most 1024"), std::string::npos);
}

TEST(ViewerProtocol, ReasonsShowNoControlCharactersAndStayShort) {
  const std::string why = refusal(R"({"type":"settings","preset":"a\u0000b\nc)" + std::string(300, 'y') + R"("})");
  EXPECT_NE(why.find("preset: unknown"), std::string::npos) << why;
  for (char c : why) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << why;
  EXPECT_LE(why.size(), 80u);
}

TEST(ViewerProtocol, ServerMessagesAreJson) {
  ViewState s;
  s.preset = 1;
  s.target = Target::rgba16f;
  const auto hello = nlohmann::json::parse(hello_message(true, kPresets, s, "jpeg", 512, 256));
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["role"], "steer");
  EXPECT_EQ(hello["state"]["preset"], "ct-bone");
  EXPECT_EQ(hello["state"]["target"], "rgba16f");
  EXPECT_EQ(hello["width"], 512);
  EXPECT_EQ(hello["limits"]["max_message_bytes"], ViewerLimits::max_message_bytes);
  FrameReport r;
  r.seq = 7;
  r.refined = false;
  r.render_ms = 1.5;
  r.slices_per_voxel = 0.25;
  r.state = s;
  r.target = "rgba32f";
  r.warning = "--target rgba16f: \"over\" the limit";
  const auto frame = nlohmann::json::parse(frame_message(r, kPresets));
  EXPECT_EQ(frame["target"], "rgba32f");
  EXPECT_EQ(frame["warning"], "--target rgba16f: \"over\" the limit");
  EXPECT_EQ(frame["quality"], "interactive");
  EXPECT_EQ(frame["seq"], 7);
  EXPECT_EQ(frame["stats"]["render_ms"], 1.5);
  EXPECT_EQ(frame["slices_per_voxel"], 0.25);
  EXPECT_EQ(frame["state"]["slices_per_voxel"], 1);
  EXPECT_EQ(nlohmann::json::parse(role_message(false))["role"], "watch");
  EXPECT_EQ(nlohmann::json::parse(notice_message("a \"quoted\"\nline"))["text"], "a \"quoted\"\nline");
}

TEST(SteeringInbox, KeepsTheNewestRequestAndWakesTheLoop) {
  SteeringInbox inbox{ViewState{}};
  const uint64_t start = inbox.snapshot().version;
  std::thread poster([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    inbox.post(ViewRequest{10, 0, 1, true});
    inbox.post(ViewRequest{20, 5, 1, true});
  });
  SteeringInbox::Snapshot s = inbox.wait_for_change(start, std::chrono::seconds(10));
  poster.join();
  s = inbox.snapshot();
  EXPECT_EQ(s.version, start + 2);
  EXPECT_EQ(s.state.azimuth, 20);
  EXPECT_TRUE(s.interacting);
  inbox.post(SettingsRequest{1, std::nullopt, std::nullopt});
  EXPECT_FALSE(inbox.snapshot().interacting);  // settings are rendered refined
  EXPECT_EQ(inbox.snapshot().state.azimuth, 20);
}

TEST(SteeringInbox, WaitingWithoutRequestsTimesOut) {
  SteeringInbox inbox{ViewState{}};
  const auto before = std::chrono::steady_clock::now();
  const SteeringInbox::Snapshot s = inbox.wait_for_change(inbox.snapshot().version, std::chrono::milliseconds(30));
  EXPECT_GE(std::chrono::steady_clock::now() - before, std::chrono::milliseconds(29));
  EXPECT_EQ(s.version, 0u);
}

}  // namespace
}  // namespace volren
