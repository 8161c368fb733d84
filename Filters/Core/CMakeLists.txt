# VTK-free algorithms: splines, leaflet meshing, chordae topology, suture pairing, deck text.
add_library(MitralKitCore STATIC
  Geometry.cxx
  ValveFrame.cxx
  CubicSpline.cxx
  LeafletSurface.cxx TraceNoise.cxx
  CloudOrdering.cxx
  LeafletBuilder.cxx
  GridRelaxation.cxx
  LeafletMesh.cxx
  MeshQuality.cxx
  AbaqusDeck.cxx CalculixDeck.cxx DeckSections.cxx DeckValidation.cxx
  DeckModelBuilder.cxx
  ChordaeTopology.cxx
  ChordaeBuilder.cxx
  ChordaeEditing.cxx
  ScallopClefts.cxx
  ShellTopology.cxx
  BoxGrid.cxx
  SurfaceCut.cxx
  AnnulusCurve.cxx SurfacePaths.cxx SurfaceColumns.cxx
  SuturePairing.cxx
  ResectionPresets.cxx
  Resection.cxx AnnularPlication.cxx
  EdgeToEdgeStitch.cxx
  AnnuloplastyRing.cxx SutureLineFollowing.cxx
  ModelPacking.cxx
  ValveMeasures.cxx
  AnnulusHeight.cxx ClosureMeasures.cxx
  ClosureSolver.cxx
  MembraneMaterial.cxx MembraneElements.cxx BendingHinges.cxx ChordaeCables.cxx LeafletContact.cxx
  ClosureValidation.cxx LeafletIntersections.cxx
  ClosureThreads.cxx
  SystolicChordLength.cxx
  FrdResults.cxx)
add_library(MitralKit::Core ALIAS MitralKitCore)
# What a 3D Slicer markups file says, from the values its JSON parser found.
target_sources(MitralKitCore PRIVATE SlicerMarkups.cxx)
target_include_directories(MitralKitCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MitralKitCore PUBLIC Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(MitralKitCore PUBLIC Threads::Threads)
target_compile_options(MitralKitCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>)
