// The bundled defaults under data/ must be what the project's own generators make.

#include <gtest/gtest.h>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"

namespace {

TEST(BundledData, SampleMeshIsWhatItsGeneratorMakes) {
  hes_test::TempDir dir;
  const auto fresh = dir / "organ.ply";
  const auto r =
      hes_test::run((hes_test::binDir() / "hes-make-sample-mesh").string(), {fresh.string()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string committed =
      hes_test::readText(hes_test::sourceDir() / "data" / "sample" / "organ.ply");
  ASSERT_FALSE(committed.empty());
  EXPECT_TRUE(hes_test::readText(fresh) == committed)
      << "data/sample/organ.ply is stale: regenerate it with hes-make-sample-mesh";
}

TEST(BundledData, GeneratorRefusesAMissingArgument) {
  const auto r = hes_test::run((hes_test::binDir() / "hes-make-sample-mesh").string(), {});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("usage"), std::string::npos);
}

}  // namespace
