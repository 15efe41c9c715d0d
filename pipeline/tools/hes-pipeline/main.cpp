// hes-pipeline: the command line of the segmentation pipeline.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "PipelineCommands.h"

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
  auto* dicom = segment->add_option("--dicom", seg.dicom, "DICOM series folder");
  auto* volume = segment->add_option("--volume", seg.volume, "MetaImage volume (.mha, .mhd)");
  auto* caseDir = segment->add_option(
      "--case", seg.caseDir, "case folder: series, seeds, window and truth from its case.json");
  dicom->excludes(volume);
  caseDir->excludes(dicom)->excludes(volume);
  segment->add_option("--series", seg.series, "SeriesInstanceUID when the folder has several");
  auto* seed = segment->add_option("--seed", seg.seeds, "seed voxel i,j,k (three times)")
                   ->take_all()
                   ->allow_extra_args(false);
  auto* seedMm = segment->add_option("--seed-mm", seg.seedsMm, "seed point x,y,z in patient mm")
                     ->allow_extra_args(false);
  seed->excludes(seedMm);
  auto* lower = segment->add_option("--lower", seg.lower, "lowest intensity of the organ");
  auto* upper = segment->add_option("--upper", seg.upper, "highest intensity of the organ");
  segment->add_option("--out", seg.out, "mask output (.mha or .mhd)")->required();
  segment->add_option("--mesh", seg.mesh, "surface output (any mesh format, e.g. .stl)");
  segment->add_option("--report", seg.report, "write the JSON run report here");
  segment->add_option("--keep", seg.keep, "write every stage's output into this folder");
  segment->add_option("--truth", seg.truth, "reference mask: print Dice and volumes");
  segment->add_flag("--quiet", seg.quiet, "no progress on stderr");

  CLI11_PARSE(app, argc, argv);
  if (app.got_subcommand("stages")) return hes::pipeline::listStages();
  if (app.got_subcommand("phantom")) return hes::pipeline::makePhantom(ph);
  if (app.got_subcommand("run")) return hes::pipeline::runPreset(rn);
  seg.haveLower = lower->count() > 0;
  seg.haveUpper = upper->count() > 0;
  if (seg.caseDir.empty() && seg.dicom.empty() == seg.volume.empty()) {
    std::fprintf(stderr, "hes-pipeline segment: give --dicom DIR, --volume FILE or --case DIR\n");
    return 2;
  }
  return hes::pipeline::segment(seg);
}
