// runLiverJob (hes_liver) on the bundled phantom: the files it writes, the case.json it writes
// run again, its mask against `hes-pipeline segment`, cancellation between and inside stages,
// and inputs it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hes_test/Command.h"
#include "hes_test/TestEnvironment.h"
#include "liver/CaseFile.h"
#include "liver/LiverJob.h"
#include "pipeline/io/MetaImage.h"
#include "pipeline/stage/Parameters.h"
#include "pipeline/stage/Runner.h"

namespace fs = std::filesystem;
namespace hl = hes::liver;
namespace hp = hes::pipeline;

namespace {

hes_test::CommandResult pipelineCommand(const std::vector<std::string>& args) {
  return hes_test::run((hes_test::binDir() / "hes-pipeline").string(), args);
}

// Every regular file under `folder` (none when it does not exist).
std::vector<fs::path> filesUnder(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::exists(folder, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(folder, ec))
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  return files;
}

sg::ref_ptr<hp::LabelVolume> readMask(const fs::path& file) {
  auto read = hp::readLabelVolume(file);
  if (auto* error = std::get_if<sg::Diagnostic>(&read)) {
    ADD_FAILURE() << error->format();
    return {};
  }
  return std::get<sg::ref_ptr<hp::LabelVolume>>(read);
}

// Voxel for voxel, on the same grid.
void expectSameMask(const fs::path& a, const fs::path& b) {
  auto first = readMask(a), second = readMask(b);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(first->geometry.sameGrid(second->geometry, 1e-9)) << a << " vs " << b;
  ASSERT_EQ(first->voxels.size(), second->voxels.size());
  std::size_t differ = 0, inside = 0;
  for (std::size_t n = 0; n < first->voxels.size(); ++n) {
    differ += (first->voxels[n] != 0) != (second->voxels[n] != 0);
    inside += first->voxels[n] != 0;
  }
  EXPECT_EQ(differ, 0u) << a << " vs " << b;
  EXPECT_GT(inside, 1000u) << "a liver, not an empty mask";
}

// Records what the job says and cancels when told: after stage `afterStage` finished, or at
// the first progress report of the stage named `inStage`.
class Recorder : public hl::LiverJobObserver {
 public:
  std::size_t afterStage = 1000;
  std::string inStage;
  std::vector<std::string> started;
  std::vector<double> fractionsAfterCancel;

  void stageStarted(std::size_t, std::size_t, const std::string& name) override {
    started.push_back(name);
  }
  void stageFinished(std::size_t index, const std::string&, double, bool) override {
    if (index == afterStage) cancel_ = true;
  }
  void progress(double fraction) override {
    if (cancel_) fractionsAfterCancel.push_back(fraction);
    if (!inStage.empty() && !started.empty() && started.back() == inStage) cancel_ = true;
  }
  bool cancelled() const override { return cancel_; }

 private:
  std::atomic<bool> cancel_{false};
};

class LiverJob : public ::testing::Test {
 protected:
  // One phantom and one full run for the suite; each run takes a few seconds.
  static void SetUpTestSuite() {
    dir_ = new hes_test::TempDir();
    const auto made = pipelineCommand({"phantom", (*dir_ / "phantom").string()});
    ASSERT_EQ(made.exitCode, 0) << made.err;
    auto read = hp::readCaseFile(*dir_ / "phantom");
    ASSERT_TRUE(std::holds_alternative<hp::CaseFile>(read));
    phantom_ = new hp::CaseFile(std::get<hp::CaseFile>(read));
    auto input = hl::liverJobForSeries(phantom_->series, phantom_->seeds, phantom_->lower,
                                       phantom_->upper, *dir_ / "out");
    ASSERT_TRUE(std::holds_alternative<hl::LiverJobInput>(input));
    Recorder observer;
    sg::Registry registry;
    result_ = new hl::LiverJobResult(
        hl::runLiverJob(std::get<hl::LiverJobInput>(input), registry, observer));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete phantom_;
    delete dir_;
  }
  // The phantom's job into `out`, with the observer given.
  static hl::LiverJobResult runInto(const fs::path& out, hl::LiverJobObserver& observer) {
    auto input = hl::liverJobForSeries(phantom_->series, phantom_->seeds, phantom_->lower,
                                       phantom_->upper, out);
    EXPECT_TRUE(std::holds_alternative<hl::LiverJobInput>(input));
    sg::Registry registry;
    return hl::runLiverJob(std::get<hl::LiverJobInput>(input), registry, observer);
  }
  static hes_test::TempDir* dir_;
  static hp::CaseFile* phantom_;
  static hl::LiverJobResult* result_;
};

hes_test::TempDir* LiverJob::dir_ = nullptr;
hp::CaseFile* LiverJob::phantom_ = nullptr;
hl::LiverJobResult* LiverJob::result_ = nullptr;

}  // namespace

TEST_F(LiverJob, WritesTheSceneTheMaskTheCaseAndTheReport) {
  ASSERT_TRUE(result_->ok()) << result_->error->format();
  EXPECT_FALSE(result_->cancelled);
  const fs::path out = *dir_ / "out";
  for (const char* name : {"liver.osgt", "liver.ply", "liver_texture.png", "liver_normal.png",
                           "liver_mask.mha", "case.json", "report.json"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_NE(std::find(result_->written.begin(), result_->written.end(), out / name),
              result_->written.end())
        << name << " not among the files the result names";
  }
  EXPECT_EQ(result_->sceneFile, out / "liver.osgt");
  EXPECT_EQ(result_->maskFile, out / "liver_mask.mha");
  EXPECT_EQ(result_->caseFile, out / "case.json");
  EXPECT_EQ(result_->triangles, 12000.0);
  EXPECT_GT(result_->volumeMl, 100.0);
  EXPECT_GT(result_->totalMs, 0.0);
  EXPECT_EQ(result_->seeds, phantom_->seeds);
  ASSERT_TRUE(result_->scene && result_->mask) << "the scene and the mask in memory";
  auto written = readMask(out / "liver_mask.mha");
  ASSERT_TRUE(written);
  EXPECT_EQ(written->voxels, result_->mask->voxels);
  // The report names the new files among its outputs, and holds what the result says.
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report, result_->report);
  std::vector<std::string> outputs;
  for (const auto& file : report["outputs"])
    outputs.push_back(file.get<std::string>());
  for (const char* name : {"liver.osgt", "liver.ply", "liver_mask.mha", "case.json"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), name), outputs.end()) << name;
  EXPECT_EQ(report["preset"], "paper");
}

TEST_F(LiverJob, TheCaseFileHoldsTheChoiceAndNoPatientData) {
  ASSERT_TRUE(result_->ok()) << result_->error->format();
  auto read = hp::readCaseFile(*dir_ / "out");
  ASSERT_TRUE(std::holds_alternative<hp::CaseFile>(read))
      << std::get<sg::Diagnostic>(read).format();
  const auto& written = std::get<hp::CaseFile>(read);
  EXPECT_EQ(written.seeds, phantom_->seeds);
  EXPECT_EQ(written.lower, phantom_->lower);
  EXPECT_EQ(written.upper, phantom_->upper);
  EXPECT_EQ(written.preset, "paper");
  EXPECT_TRUE(fs::equivalent(written.series, phantom_->series));
  // Only these keys: the choice, where the series is, and the grid; no DICOM header value.
  std::ifstream in(*dir_ / "out" / "case.json");
  const auto json = nlohmann::json::parse(in);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items())
    keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"dims", "lower", "preset", "seeds_ijk", "seeds_note",
                                            "series", "spacing_mm", "upper"}));
  const std::string text = hes_test::readText(*dir_ / "out" / "case.json");
  for (const char* tag : {"PatientName", "PatientID", "BirthDate", "HES^Phantom"})
    EXPECT_EQ(text.find(tag), std::string::npos) << tag << " in\n" << text;
}

// What the check relies on: the job's mask is segment's for the same seeds and window.
TEST_F(LiverJob, MaskIsSegmentsForTheSameSeedsAndWindow) {
  ASSERT_TRUE(result_->ok()) << result_->error->format();
  const fs::path segmented = *dir_ / "segment.mha";
  const auto run = pipelineCommand(
      {"segment", "--case", (*dir_ / "phantom").string(), "--out", segmented.string(), "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  expectSameMask(*dir_ / "out" / "liver_mask.mha", segmented);
}

TEST_F(LiverJob, ItsCaseFileRepeatsTheRun) {
  ASSERT_TRUE(result_->ok()) << result_->error->format();
  // Through the library, as a viewer would reopen a saved choice.
  hp::SegmentationRequest request;
  request.caseDir = (*dir_ / "out").string();
  auto input = hl::liverJobFromRequest(request, *dir_ / "again");
  ASSERT_TRUE(std::holds_alternative<hl::LiverJobInput>(input)) << std::get<std::string>(input);
  EXPECT_EQ(std::get<hl::LiverJobInput>(input).preset, "paper");
  hl::LiverJobObserver quiet;
  sg::Registry registry;
  const auto again = hl::runLiverJob(std::get<hl::LiverJobInput>(input), registry, quiet);
  ASSERT_TRUE(again.ok()) << again.error->format();
  expectSameMask(*dir_ / "out" / "liver_mask.mha", *dir_ / "again" / "liver_mask.mha");
  // And through the command line.
  const auto run = pipelineCommand(
      {"liver", "--case", (*dir_ / "out").string(), "--out", (*dir_ / "cli").string(), "--quiet"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("liver_mask.mha, case.json"), std::string::npos) << run.out;
  expectSameMask(*dir_ / "out" / "liver_mask.mha", *dir_ / "cli" / "liver_mask.mha");
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "cli" / "case.json"));
}

// Cancelled after the source, in the middle, and after the last step (while the files are
// written): cancelled, said so, and no file left.
TEST_F(LiverJob, CancelledAfterAStepLeavesNoFiles) {
  for (std::size_t step : {0u, 4u, 8u}) {
    SCOPED_TRACE("cancelled after step " + std::to_string(step + 1));
    const fs::path out = *dir_ / ("cancel-" + std::to_string(step));
    Recorder observer;
    observer.afterStage = step;
    const auto result = runInto(out, observer);
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.cancelled);
    EXPECT_NE(result.error->format().find("cancelled"), std::string::npos)
        << result.error->format();
    EXPECT_EQ(observer.started.size(), step + 1) << "no step started after the cancel";
    EXPECT_TRUE(filesUnder(out).empty());
    EXPECT_TRUE(result.written.empty());
    EXPECT_FALSE(fs::exists(out)) << "the folder the job made goes too";
  }
}

// The long stages ask inside their loops: cancelled at a stage's first progress report, the
// stage stops before its main loop is far in.
TEST_F(LiverJob, CancelledInsideALongStageStopsIt) {
  struct Case {
    const char* stage;
    double mostDone;  // the largest fraction the stage may still report
  };
  // levelset: the iterations report from 0.4 on; smooth: 1/25 per round; decimate: 1/32 per
  // report; uv asks before its first face.
  for (const Case c :
       {Case{"levelset", 0.39}, Case{"smooth", 0.05}, Case{"decimate", 0.07}, Case{"uv", 0.0}}) {
    SCOPED_TRACE(c.stage);
    const fs::path out = *dir_ / (std::string("inside-") + c.stage);
    Recorder observer;
    observer.inStage = c.stage;
    const auto result = runInto(out, observer);
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.cancelled);
    EXPECT_NE(result.error->format().find("the run was cancelled"), std::string::npos)
        << result.error->format();
    EXPECT_NE(result.error->format().find(c.stage), std::string::npos) << result.error->format();
    ASSERT_FALSE(observer.started.empty());
    EXPECT_EQ(observer.started.back(), c.stage) << "no later stage started";
    ASSERT_FALSE(result.outcome.stages.empty());
    EXPECT_EQ(result.outcome.stages.back().name, c.stage);
    for (double f : observer.fractionsAfterCancel)
      EXPECT_LE(f, c.mostDone) << "the stage went on after the cancel";
    EXPECT_TRUE(filesUnder(out).empty());
  }
}

// runChain (segment's and run's runner) asks between stages too.
TEST_F(LiverJob, ChainStopsWhenCancelledBetweenStages) {
  sg::Registry registry;
  auto dicom = hp::loadStage(registry, "dicom");
  auto levelset = hp::loadStage(registry, "levelset");
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::Stage>>(dicom));
  ASSERT_TRUE(std::holds_alternative<sg::ref_ptr<hp::Stage>>(levelset));
  Recorder observer;
  observer.afterStage = 0;
  const auto outcome = hp::runChain(
      {std::get<sg::ref_ptr<hp::Stage>>(dicom), std::get<sg::ref_ptr<hp::Stage>>(levelset)},
      {{{"folder", phantom_->series.string()}},
       {{"seeds", hp::formatIVec3List(phantom_->seeds)},
        {"lower", std::to_string(phantom_->lower)},
        {"upper", std::to_string(phantom_->upper)}}},
      {}, observer);
  EXPECT_TRUE(outcome.cancelled);
  ASSERT_TRUE(outcome.error);
  EXPECT_NE(outcome.error->format().find("before stage 2 'levelset'"), std::string::npos)
      << outcome.error->format();
  EXPECT_NE(outcome.error->format().find("the run was cancelled"), std::string::npos);
  EXPECT_EQ(outcome.outputs.size(), 1u);
  EXPECT_EQ(observer.started, (std::vector<std::string>{"dicom"}));
}

TEST_F(LiverJob, FailedJobLeavesNoFiles) {
  const fs::path out = *dir_ / "failed";
  auto input = hl::liverJobForSeries(phantom_->series, {{1000, 1, 1}, {1, 1000, 1}, {1, 1, 1000}},
                                     phantom_->lower, phantom_->upper, out);
  ASSERT_TRUE(std::holds_alternative<hl::LiverJobInput>(input));
  hl::LiverJobObserver quiet;
  sg::Registry registry;
  const auto result = hl::runLiverJob(std::get<hl::LiverJobInput>(input), registry, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_FALSE(result.cancelled);
  EXPECT_NE(result.error->format().find("outside the volume"), std::string::npos)
      << result.error->format();
  EXPECT_FALSE(fs::exists(out));
}

TEST(LiverJobInput, BadInputsNameWhatIsWrong) {
  hes_test::TempDir dir;
  const fs::path out = dir / "out";
  const std::vector<glm::ivec3> three{{1, 1, 1}, {1, 1, 2}, {1, 1, 3}};
  const auto error = [](const std::variant<hl::LiverJobInput, sg::Diagnostic>& made) {
    if (const auto* d = std::get_if<sg::Diagnostic>(&made)) return d->format();
    return std::string("(accepted)");
  };
  fs::create_directories(dir / "series");
  // Missing seeds.
  auto text = error(hl::liverJobForSeries(dir / "series", {{1, 1, 1}}, 10, 20, out));
  EXPECT_NE(text.find("seeds"), std::string::npos) << text;
  EXPECT_NE(text.find("got 1"), std::string::npos) << text;
  // A window upside down, or empty.
  text = error(hl::liverJobForSeries(dir / "series", three, 20, 10, out));
  EXPECT_NE(text.find("lower threshold (20)"), std::string::npos) << text;
  text = error(hl::liverJobForSeries(dir / "series", three, 10, 10, out));
  EXPECT_NE(text.find("below the upper (10)"), std::string::npos) << text;
  // A series that is not there.
  text = error(hl::liverJobForSeries(dir / "no-such-series", three, 10, 20, out));
  EXPECT_NE(text.find((dir / "no-such-series").string()), std::string::npos) << text;
  EXPECT_NE(text.find("no such DICOM folder or volume file"), std::string::npos) << text;

  // Filled in by hand: the job itself refuses, naming the input, and writes nothing.
  hl::LiverJobInput input;
  input.sourceStage = "volume";
  input.sourcePath = (dir / "none.mha").string();
  input.sourceValues = {{"file", input.sourcePath}};
  input.seeds = three;
  input.lower = 10;
  input.upper = 20;
  input.out = out;
  hl::LiverJobObserver quiet;
  sg::Registry registry;
  auto result = hl::runLiverJob(input, registry, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->format().find("none.mha: no such volume file"), std::string::npos)
      << result.error->format();
  input.truth = (dir / "no-truth.mha").string();
  result = hl::runLiverJob(input, registry, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->format().find("no-truth.mha: no such reference mask"), std::string::npos)
      << result.error->format();
  input.truth.clear();
  input.preset = "no-such-preset";
  result = hl::runLiverJob(input, registry, quiet);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error->format().find("no-such-preset"), std::string::npos)
      << result.error->format();
  EXPECT_FALSE(fs::exists(out));

  // Command-line style: the CLI's sentences.
  hp::SegmentationRequest request;
  request.dicom = (dir / "series").string();
  request.lower = 10;
  request.upper = 20;
  request.haveLower = request.haveUpper = true;
  auto fromRequest = hl::liverJobFromRequest(request, out);
  ASSERT_TRUE(std::holds_alternative<std::string>(fromRequest));
  EXPECT_NE(std::get<std::string>(fromRequest).find("needs three seeds"), std::string::npos);
  request.seeds = {"1,1,1", "1,1,2", "1,1,3"};
  request.dicom = (dir / "gone").string();
  fromRequest = hl::liverJobFromRequest(request, out);
  ASSERT_TRUE(std::holds_alternative<std::string>(fromRequest));
  EXPECT_NE(std::get<std::string>(fromRequest).find("gone: no such folder"), std::string::npos);
}
