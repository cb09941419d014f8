# ctest fixtures of phantom studies beside `small_study`: a phantom of SIZE prepared by the
# real programs into <DATA>/<NAME>-study, from NIfTI (<DATA>/<NAME>/ct.nii.gz, with its truth
# JSON) or, with -DDICOM=1, from the same phantom written as a DICOM series
# (<DATA>/<NAME>/dicom). Remade only when either program changed (a stamp, as MakeSmallStudy).
# cmake -DPHANTOM=<wvc-phantom> -DPREPARE=<wvc-prepare> -DDATA=<dir> -DSIZE=<size>
#       -DNAME=<name> [-DDICOM=1] [-DARTEFACTS="--noise 60"] -P this
set(dir "${DATA}/${NAME}")
set(study "${DATA}/${NAME}-study")
set(stamp "${DATA}/${NAME}-study.stamp")
file(TIMESTAMP "${PHANTOM}" phantomTime "%Y-%m-%dT%H:%M:%S" UTC)
file(TIMESTAMP "${PREPARE}" prepareTime "%Y-%m-%dT%H:%M:%S" UTC)
file(SIZE "${PHANTOM}" phantomSize)
file(SIZE "${PREPARE}" prepareSize)
set(wanted "${phantomTime} ${phantomSize} ${prepareTime} ${prepareSize} ${SIZE} ${DICOM} ${ARTEFACTS}")
if(EXISTS "${study}/study.json" AND EXISTS "${stamp}")
  file(READ "${stamp}" have)
  if(have STREQUAL wanted)
    message(STATUS "${NAME} study up to date: ${study}")
    return()
  endif()
endif()
file(REMOVE "${stamp}")
file(REMOVE_RECURSE "${dir}")
file(MAKE_DIRECTORY "${dir}")
separate_arguments(artefactArgs UNIX_COMMAND "${ARTEFACTS}")
execute_process(COMMAND "${PHANTOM}" -o "${dir}/ct.nii.gz" --size ${SIZE} --seed 1 ${artefactArgs}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wvc-phantom failed (${rc})")
endif()
set(input "${dir}/ct.nii.gz")
if(DICOM)
  execute_process(COMMAND "${PHANTOM}" --dicom "${dir}/dicom" --size ${SIZE} --seed 1
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "wvc-phantom --dicom failed (${rc})")
  endif()
  set(input "${dir}/dicom")
endif()
execute_process(COMMAND "${PREPARE}" "${input}" -o "${study}" --force RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wvc-prepare failed (${rc})")
endif()
file(WRITE "${stamp}" "${wanted}")
