// hes-pipeline: the command line of the segmentation pipeline.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "PipelineCommands.h"

namespace {

struct InputOptions {
  CLI::Option* lower;
  CLI::Option* upper;
};

// The series, seeds and window options that segment and liver share.
InputOptions addInputOptions(CLI::App* command, hes::pipeline::SegmentArguments& a) {
  auto* dicom = command->add_option("--dicom", a.dicom, "DICOM series folder");
  auto* volume = command->add_option("--volume", a.volume, "MetaImage volume (.mha, .mhd)");
  auto* caseDir = command->add_option(
      "--case", a.caseDir, "case folder: series, seeds, window and truth from its case.json");
  dicom->excludes(volume);
  caseDir->excludes(dicom)->excludes(volume);
  command->add_option("--series", a.series, "SeriesInstanceUID when the folder has several");
  auto* seed = command->add_option("--seed", a.seeds, "seed voxel i,j,k (three times)")
                   ->take_all()
                   ->allow_extra_args(false);
  auto* seedMm = command->add_option("--seed-mm", a.seedsMm, "seed point x,y,z in patient mm")
                     ->allow_extra_args(false);
  seed->excludes(seedMm);
  InputOptions options;
  options.lower = command->add_option("--lower", a.lower, "lowest intensity of the organ");
  options.upper = command->add_option("--upper", a.upper, "highest intensity of the organ");
  command->add_flag("--quiet", a.quiet, "no progress on stderr");
  return options;
}

bool haveInput(const hes::pipeline::SegmentArguments& a, const char* command) {
  if (a.caseDir.empty() && a.dicom.empty() == a.volume.empty()) {
    std::fprintf(stderr, "hes-pipeline %s: give --dicom DIR, --volume FILE or --case DIR\n",
                 command);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HES pipeline: DICOM or MetaImage to a liver mask and surface"};
  app.require_subcommand(1);

  app.add_subcommand("stages", "list the stages with their parameters, defaults and help");

  hes::pipeline::PhantomArguments ph;
  auto* phantom = app.add_subcommand("phantom", "write the synthetic phantom case into a folder");
  phantom->add_option("out", ph.out, "a new or empty folder")->required();
  phantom->add_option("--seed", ph.seed, "phantom seed (the default is 1)");

  hes::pipeline::RunArguments rn;
  auto* run = app.add_subcommand("run", "run a chain of stages from a preset JSON file");
  run->add_option("preset", rn.preset, "{\"stages\":[{\"stage\":..,\"parameters\":{..}}, ..]}")
      ->required();
  run->add_option("--input", rn.input, "replaces the first stage's folder or file");
  run->add_option("--keep", rn.keep, "write every stage's output into this folder");
  run->add_option("--report", rn.report, "write the JSON run report here");
  run->add_flag("--quiet", rn.quiet, "no progress on stderr");

  hes::pipeline::SegmentArguments seg;
  auto* segment = app.add_subcommand("segment", "threshold level set from three seeds");
  const InputOptions segmentInput = addInputOptions(segment, seg);
  segment->add_option("--out", seg.out, "mask output (.mha or .mhd)")->required();
  segment->add_option("--mesh", seg.mesh, "surface output (any mesh format, e.g. .stl)");
  segment->add_option("--report", seg.report, "write the JSON run report here");
  segment->add_option("--keep", seg.keep, "write every stage's output into this folder");
  segment->add_option("--truth", seg.truth, "reference mask: print Dice and volumes");

  hes::pipeline::LiverArguments lv;
  auto* liver = app.add_subcommand(
      "liver", "the paper's whole pipeline: segment, mesh, smooth, decimate, texture, scene");
  const InputOptions liverInput = addInputOptions(liver, lv.input);
  liver
      ->add_option("--out", lv.out,
                   "output folder: liver.osgt, liver.ply, textures, liver_mask.mha (the level "
                   "set's mask), case.json (series, seeds, window and preset: --case OUT "
                   "repeats the run), report.json")
      ->required();
  auto* preset = liver->add_option("--preset", lv.preset,
                                   "parameters of the steps: a preset name or a JSON file "
                                   "(default: the case's, else paper, the paper's Table 1)");
  liver->add_flag("--keep", lv.keep, "also write every step's output into OUT/steps/");
  liver->add_option("--truth", lv.input.truth,
                    "reference mask (.mha or a DICOM folder): report the model's distance to "
                    "its surface and both volumes (a case's own is used without this)");
  liver->add_flag("--no-truth", lv.noTruth, "skip the comparison with the case's reference");

  CLI11_PARSE(app, argc, argv);
  if (app.got_subcommand("stages")) return hes::pipeline::listStages();
  if (app.got_subcommand("phantom")) return hes::pipeline::makePhantom(ph);
  if (app.got_subcommand("run")) return hes::pipeline::runPreset(rn);
  if (app.got_subcommand("liver")) {
    lv.input.haveLower = liverInput.lower->count() > 0;
    lv.input.haveUpper = liverInput.upper->count() > 0;
    lv.havePreset = preset->count() > 0;
    if (!haveInput(lv.input, "liver")) return 2;
    return hes::pipeline::liver(lv);
  }
  seg.haveLower = segmentInput.lower->count() > 0;
  seg.haveUpper = segmentInput.upper->count() > 0;
  if (!haveInput(seg, "segment")) return 2;
  return hes::pipeline::segment(seg);
}
