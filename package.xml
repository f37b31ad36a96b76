<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- Lets colcon (and rosdep) build ompl_dirt in a workspace as a plain CMake package. The version must equal
     project(VERSION) in CMakeLists.txt (test package_xml_version checks it). The benchmarks also need Google Benchmark
     (and their report Python 3 with numpy); the CMake option OMPL_DIRT_BUILD_BENCHMARKS=OFF leaves them out. -->
<package format="3">
  <name>ompl_dirt</name>
  <version>0.1.0</version>
  <description>
    DIRT, an asymptotically optimal kinodynamic planner for OMPL (an ompl::base::Planner), with curated and learned
    maneuver samplers, a duration-optimal SST and a treaded-vehicle model.
  </description>
  <maintainer email="maintainers@users.noreply.ompldirt.example">ompl_dirt maintainers</maintainer>
  <!-- The repository does not state a license yet. -->
  <license>TODO</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>ompl</depend>
  <depend>eigen</depend>
  <depend>fcl</depend>
  <depend>boost</depend>
  <depend>yaml-cpp</depend>
  <depend>libpng-dev</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
