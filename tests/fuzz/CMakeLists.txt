# tests/fuzz: libFuzzer targets (cmake/WvcFuzzing.cmake) for the protocol parser, the scan
# readers (NIfTI, MetaImage, NRRD, VTI) and the study folder reader, with their seed corpora
# checked in under corpus/NAME and every crash input they found kept under regressions/NAME.
# make_seed_corpus rewrites the protocol seeds (make_seed_corpus corpus/fuzz_protocol_parser);
# the file fuzzers write theirs with WVC_FUZZ_WRITE_SEEDS=DIR.
add_executable(make_seed_corpus make_seed_corpus.cxx)
target_link_libraries(make_seed_corpus PRIVATE wvc_protocol)

set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
get_target_property(protocol_dir wvc_protocol SOURCE_DIR)
get_target_property(core_dir wvc_core SOURCE_DIR)
get_target_property(study_dir wvc_study SOURCE_DIR)
get_target_property(vtk_include VTK::CommonCore INTERFACE_INCLUDE_DIRECTORIES)

file(GLOB protocol_sources ${protocol_dir}/src/*.cxx)
wvc_add_fuzzer(NAME fuzz_protocol_parser LABEL remote RUNS 250000
  CORPUS ${corpus}/fuzz_protocol_parser
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_protocol_parser.cxx ${protocol_sources}
  INCLUDES ${protocol_dir}/include ${protocol_dir}/src ${core_dir}/include
  MAX_LEN 70000)

set(vtk_libs)
foreach(module CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
    CommonTransforms IOCore IOImage IOXML IOXMLParser)
  list(APPEND vtk_libs $<TARGET_FILE:VTK::${module}>)
endforeach()
set(volume_sources VolumeFileReader VolumeFileHeader VolumeChecks VolumeReaderMessages
  VolumeReaderOutputWindow NiftiHeaderCheck VtkXmlFileCheck XmlStartTag XmlTagScanner)
list(TRANSFORM volume_sources PREPEND ${study_dir}/src/)
list(TRANSFORM volume_sources APPEND .cxx)
wvc_add_fuzzer(NAME fuzz_volume_files LABEL unit RUNS 3000 CORPUS ${corpus}/fuzz_volume_files
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_volume_files.cxx ${volume_sources}
  INCLUDES ${study_dir}/include ${study_dir}/src ${core_dir}/include ${vtk_include}
  LIBS ${vtk_libs} ${ZLIB_LIBRARIES} MAX_LEN 65536)

set(folder_sources StudyFolder StudyFolderStaging StudyFileChecks StudyVtkFiles
  StudyCenterlineCsv VtkXmlFileCheck XmlStartTag XmlTagScanner)
list(TRANSFORM folder_sources PREPEND ${study_dir}/src/)
list(TRANSFORM folder_sources APPEND .cxx)
wvc_add_fuzzer(NAME fuzz_study_folder LABEL unit RUNS 6000 CORPUS ${corpus}/fuzz_study_folder
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_study_folder.cxx ${folder_sources}
          ${core_dir}/src/AtomicFile.cxx
  INCLUDES ${study_dir}/include ${study_dir}/src ${core_dir}/include ${vtk_include}
  LIBS ${vtk_libs} ${ZLIB_LIBRARIES} MAX_LEN 65536)
