#include <gtest/gtest.h>

#include "hes_test/TestEnvironment.h"
#include "interact/KioskConfig.h"

namespace hes::interact {
namespace {

KioskConfigResult parse(const std::string& text) {
  return parseKioskConfig(text, "/kiosk/config.json");
}

// The error of a config that must fail, formatted as the user sees it.
std::string errorOf(const std::string& text) {
  const KioskConfigResult result = parse(text);
  EXPECT_FALSE(result.ok()) << text;
  return result.ok() ? std::string() : result.error->format();
}

TEST(KioskConfig, NoFileGivesTheDefaults) {
  const KioskConfigResult result = loadKioskConfig(std::nullopt);
  ASSERT_TRUE(result.ok());
  const KioskConfig& c = result.config;
  EXPECT_EQ(c.monitor, 0);
  EXPECT_EQ(c.idleRotateAfterS, 20.0);
  EXPECT_EQ(c.rotateDegreesPerS, 6.0);
  EXPECT_EQ(c.homeAfterS, 60.0);
  ASSERT_EQ(c.exitChord.size(), 4u);
  EXPECT_EQ(c.exitChord[3].codes, std::vector<int>{key::Q});
  ASSERT_EQ(c.healthKeys.size(), 5u);
  EXPECT_EQ(c.healthKeys[0].key.codes, std::vector<int>{key::D0 + 1});
  EXPECT_EQ(c.healthKeys[0].preset, "F0");
  EXPECT_EQ(c.healthKeys[1].key.codes, std::vector<int>{key::D0 + 2});
  EXPECT_EQ(c.healthKeys[1].preset, "F2");
  EXPECT_EQ(c.healthKeys[4].key.codes, std::vector<int>{key::D0 + 5});
  EXPECT_EQ(c.healthKeys[4].preset, "F4+");
  EXPECT_TRUE(c.model.empty());
  EXPECT_GT(c.messageSeconds, 0.0);
}

TEST(KioskConfig, ReadsEveryKey) {
  const KioskConfigResult result = parse(R"({
    "monitor": 1,
    "idle_rotate_after_s": 12.5,
    "rotate_degrees_per_s": -4,
    "home_after_s": 90,
    "home_animation_s": 0.5,
    "exit_chord": ["Q", "shift", "ctrl"],
    "health_keys": {"F1": "F0", "c": "cirrhosis", "7": 9.5, "h": "healthy"},
    "model": "models/liver.osgt",
    "message_seconds": 3
  })");
  ASSERT_TRUE(result.ok()) << result.error->format();
  const KioskConfig& c = result.config;
  EXPECT_EQ(c.monitor, 1);
  EXPECT_EQ(c.idleRotateAfterS, 12.5);
  EXPECT_EQ(c.rotateDegreesPerS, -4.0);
  EXPECT_EQ(c.homeAfterS, 90.0);
  EXPECT_EQ(c.homeAnimationS, 0.5);
  ASSERT_EQ(c.exitChord.size(), 3u);
  EXPECT_EQ(c.exitChord[2].modifierBit, mod::Control);
  ASSERT_EQ(c.healthKeys.size(), 4u);
  const auto find = [&](int code) -> const HealthKey* {
    for (const auto& h : c.healthKeys)
      if (h.key.codes == std::vector<int>{code}) return &h;
    return nullptr;
  };
  ASSERT_TRUE(find(key::F1));
  EXPECT_EQ(find(key::F1)->preset, "F0");
  EXPECT_EQ(find(key::F1)->youngsModulusKPa, 5.0);
  ASSERT_TRUE(find(key::A + ('c' - 'a')));
  EXPECT_EQ(find(key::A + ('c' - 'a'))->preset, "F4");
  EXPECT_EQ(find(key::A + ('c' - 'a'))->youngsModulusKPa, 13.0);
  ASSERT_TRUE(find(key::D0 + 7));
  EXPECT_TRUE(find(key::D0 + 7)->preset.empty());
  EXPECT_EQ(find(key::D0 + 7)->youngsModulusKPa, 9.5);
  EXPECT_EQ(c.model, std::filesystem::path("/kiosk/models/liver.osgt"));
  EXPECT_EQ(c.messageSeconds, 3.0);
}

TEST(KioskConfig, NullTurnsIdleBehaviourOff) {
  const KioskConfigResult result =
      parse(R"({"idle_rotate_after_s": null, "home_after_s": null, "health_keys": {}})");
  ASSERT_TRUE(result.ok());
  EXPECT_FALSE(result.config.idleRotateAfterS);
  EXPECT_FALSE(result.config.homeAfterS);
  EXPECT_TRUE(result.config.healthKeys.empty());
}

TEST(KioskConfig, LoadsAFileAndNamesAMissingOne) {
  hes_test::TempDir dir;
  const auto file = dir.path() / "kiosk.json";
  hes_test::writeText(file, "{\"monitor\": 2, \"model\": \"liver.osgt\"}");
  const KioskConfigResult loaded = loadKioskConfig(file);
  ASSERT_TRUE(loaded.ok()) << loaded.error->format();
  EXPECT_EQ(loaded.config.monitor, 2);
  EXPECT_EQ(loaded.config.model, dir.path() / "liver.osgt");

  const auto missing = dir.path() / "absent.json";
  const KioskConfigResult failed = loadKioskConfig(missing);
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error->format().find("absent.json"), std::string::npos);
}

TEST(KioskConfig, TruncatedJsonGivesFileLineAndColumn) {
  const KioskConfigResult result = parse("{\n  \"monitor\": 1,\n  \"home_after_s\": ");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->file, "/kiosk/config.json");
  EXPECT_EQ(result.error->line, 3u);
  EXPECT_EQ(result.error->column, 19u);  // just past the end of line 3
  const std::string text = result.error->format();
  EXPECT_NE(text.find("/kiosk/config.json:3:19:"), std::string::npos) << text;
  EXPECT_NE(text.find("invalid JSON"), std::string::npos) << text;
  EXPECT_EQ(text.find("[json.exception"), std::string::npos) << text;
}

TEST(KioskConfig, GarbageIsRejectedWithItsPosition) {
  const KioskConfigResult result = parse("\n\n  kiosk please");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->line, 3u);
  EXPECT_GE(result.error->column, 3u);
  errorOf("\x01\x02\xff\xfe");
  errorOf("");
  errorOf("{\"monitor\": 1} trailing");
  errorOf("{\"monitor\": 1e999}");
}

TEST(KioskConfig, AConfigMustBeAnObject) {
  EXPECT_NE(errorOf("[1, 2]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(errorOf("\"kiosk\"").find("expected a JSON object"), std::string::npos);
}

TEST(KioskConfig, WrongTypesNameTheKeyAndItsLine) {
  const KioskConfigResult result = parse("{\n  \"monitor\": 0,\n  \"home_after_s\": \"soon\"\n}");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->line, 3u);
  EXPECT_EQ(result.error->column, 3u);
  EXPECT_NE(result.error->message.find("home_after_s"), std::string::npos);
  EXPECT_NE(result.error->message.find("string"), std::string::npos);

  EXPECT_NE(errorOf(R"({"monitor": "second"})").find("monitor"), std::string::npos);
  EXPECT_NE(errorOf(R"({"monitor": 1.5})").find("monitor"), std::string::npos);
  EXPECT_NE(errorOf(R"({"monitor": -1})").find("monitor"), std::string::npos);
  EXPECT_NE(errorOf(R"({"rotate_degrees_per_s": true})").find("rotate_degrees_per_s"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"exit_chord": "ctrl+q"})").find("exit_chord"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": ["F0"]})").find("health_keys"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": {"a": true}})").find("health_keys.a"), std::string::npos);
  EXPECT_NE(errorOf(R"({"model": 3})").find("model"), std::string::npos);
  EXPECT_NE(errorOf(R"({"message_seconds": null})").find("message_seconds"), std::string::npos);
}

TEST(KioskConfig, NegativeTimesAreRejected) {
  for (const char* key :
       {"idle_rotate_after_s", "home_after_s", "home_animation_s", "message_seconds"}) {
    const std::string text = errorOf(std::string("{\"") + key + "\": -5}");
    EXPECT_NE(text.find(key), std::string::npos) << text;
    EXPECT_NE(text.find("negative"), std::string::npos) << text;
  }
}

TEST(KioskConfig, UnknownKeysAreNamed) {
  const KioskConfigResult result = parse("{\"monitor\": 0,\n \"idle_rotate_after\": 5}");
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->message.find("unknown key \"idle_rotate_after\""), std::string::npos);
  EXPECT_EQ(result.error->line, 2u);
  EXPECT_EQ(result.error->column, 2u);
}

TEST(KioskConfig, DuplicateKeysAreRejected) {
  EXPECT_NE(errorOf(R"({"monitor": 0, "monitor": 1})").find("duplicate"), std::string::npos);
}

TEST(KioskConfig, ChordProblemsAreNamed) {
  const std::string unknown = errorOf(R"({"exit_chord": ["ctrl", "hyper", "q"]})");
  EXPECT_NE(unknown.find("exit_chord[1]"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("hyper"), std::string::npos) << unknown;
  EXPECT_NE(errorOf(R"({"exit_chord": []})").find("empty"), std::string::npos);
  EXPECT_NE(errorOf(R"({"exit_chord": ["ctrl", "alt", "shift"]})").find("besides"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"exit_chord": ["ctrl", "q", "Q"]})").find("twice"), std::string::npos);
  EXPECT_NE(errorOf(R"({"exit_chord": ["ctrl", 7]})").find("exit_chord[1]"), std::string::npos);
}

TEST(KioskConfig, HealthKeyProblemsAreNamed) {
  const std::string preset = errorOf(R"({"health_keys": {"1": "F9"}})");
  EXPECT_NE(preset.find("health_keys.1"), std::string::npos) << preset;
  EXPECT_NE(preset.find("F9"), std::string::npos) << preset;
  EXPECT_NE(preset.find("F4+"), std::string::npos) << preset;  // lists what exists
  EXPECT_NE(errorOf(R"({"health_keys": {"f13": "F0"}})").find("f13"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": {"shift": "F0"}})").find("modifier"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": {"1": -3}})").find("positive"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": {"1": 0}})").find("positive"), std::string::npos);
  EXPECT_NE(errorOf(R"({"health_keys": {"esc": "F0", "Escape": "F2"}})").find("same key"),
            std::string::npos);
  const std::string clash = errorOf(R"({"health_keys": {"q": "F0"}})");  // q is in the chord
  EXPECT_NE(clash.find("exit chord"), std::string::npos) << clash;
}

TEST(KioskConfig, AFailedParseLeavesTheDefaults) {
  const KioskConfigResult result = parse(R"({"monitor": 3, "home_after_s": -1})");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.config.monitor, 0);
}

}  // namespace
}  // namespace hes::interact
