// osg-smooth-oracle IN OUT ANGLE: reads IN with OpenSceneGraph, runs osgUtil::SmoothingVisitor with
// the crease angle ANGLE (degrees, or "pi" for exactly osg::PI) and writes OUT. osgconv offers only
// pi (--smooth) and, through its PLY reader, pi/2; the interop tests need any angle.
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>
#include <osgUtil/SmoothingVisitor>

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: osg-smooth-oracle IN OUT DEGREES|pi\n";
    return 2;
  }
  osg::ref_ptr<osg::Node> node = osgDB::readNodeFile(argv[1]);
  if (!node) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  const std::string angle = argv[3];
  osgUtil::SmoothingVisitor smoother;
  smoother.setCreaseAngle(angle == "pi" ? osg::PI : osg::DegreesToRadians(std::atof(argv[3])));
  node->accept(smoother);
  if (!osgDB::writeNodeFile(*node, argv[2])) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 1;
  }
  return 0;
}
