# Command-line tests: the programs as a user runs them (exit status, output, files written).
# vsr_cli_test(<name> RC <n> [STDOUT <regex>] [STDERR <regex>] [NOT_STDERR <regex>] [FILE <path>]
#              [CLEAN <dir>...] [COPY <src>\><dst>...] [HALF_OF <source> <copy>]
#              [PRE <prog> <args>...] [UNCHANGED <path>...] COMMAND <prog> <args>...)
# CLEAN, COPY, HALF_OF and PRE prepare the inputs at test time; UNCHANGED files must keep their
# bytes (run_cli.cmake compares them with copies made just before the command). HALF_OF writes the
# first half of <source>'s bytes to <copy> (a truncated image made from the Debian data at test
# time, never kept in the repository).
function(vsr_cli_test name)
  cmake_parse_arguments(ARG "" "RC;STDOUT;STDERR;NOT_STDERR;FILE"
                        "COMMAND;CLEAN;COPY;HALF_OF;PRE;UNCHANGED" ${ARGN})
  set(defs -DEXPECT_RC=${ARG_RC})
  if(DEFINED ARG_HALF_OF)
    string(JOIN "|" half ${ARG_HALF_OF})
    list(APPEND defs "-DHALF_OF=${half}")
  endif()
  if(DEFINED ARG_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  if(DEFINED ARG_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  if(DEFINED ARG_NOT_STDERR)
    list(APPEND defs "-DREJECT_STDERR=${ARG_NOT_STDERR}")
  endif()
  if(DEFINED ARG_FILE)
    list(APPEND defs "-DEXPECT_FILE=${ARG_FILE}")
  endif()
  foreach(k CLEAN COPY PRE UNCHANGED)
    if(DEFINED ARG_${k})
      string(JOIN "|" v ${ARG_${k}})
      list(APPEND defs "-D${k}=${v}")
    endif()
  endforeach()
  string(JOIN "|" command ${ARG_COMMAND})  # run_cli.cmake splits it again
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${defs}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS "unit;cli" TIMEOUT 180
    ENVIRONMENT "VSR_DEBIAN_DATA_DIR=${VSR_DEBIAN_DATA_DIR}")
endfunction()

set(_opencv_data "${VSR_DEBIAN_DATA_DIR}/usr/share/doc/opencv-doc/examples/data")
set(_left "${_opencv_data}/aloeL.jpg")
set(_right "${_opencv_data}/aloeR.jpg")
set(_out "${CMAKE_CURRENT_BINARY_DIR}")

# vsr-match: a stereo pair searched along the epipolar band at full resolution (aloe disparity
# at (400, 300) is about 54 px), JSON output and the surface picture.
vsr_cli_test(vsr-match.aloe-band-json RC 0
  STDOUT "\"found\": {[^}]*\"x\": 34[4-7]\\.[0-9]+[^}]*\"y\": 29[89]\\.[0-9]+|\"found\": {[^}]*\"x\": 34[4-7]\\.[0-9]+[^}]*\"y\": 30[01]\\.[0-9]+"
  FILE ${_out}/match_surface.png
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 400 300 ${_right} --subsample none
          --roi 250,290,200,20 --surface ${_out}/match_surface.png --json)
vsr_cli_test(vsr-match.text-output RC 0 STDOUT "found +[0-9.]+ [0-9.]+.*score +[0-9]+ / 1024"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 640 500 ${_left})
vsr_cli_test(vsr-match.missing-file RC 1 STDERR "image 'no/such.png' does not exist"
  COMMAND $<TARGET_FILE:vsr-match> no/such.png 10 10 ${_right})
vsr_cli_test(vsr-match.point-outside RC 1 STDERR "outside the 1282x1110 reference image"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 5000 10 ${_right})
vsr_cli_test(vsr-match.template-at-border RC 1 STDERR "crosses the border of the 128x120 sign image"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 5 5 ${_right})
vsr_cli_test(vsr-match.template-larger-than-image RC 1 STDERR "template 200x200 is larger than the 128x120"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 640 500 ${_right} --template 200x200)
vsr_cli_test(vsr-match.bad-size RC 1 STDERR "size '32' is not of the form WxH"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 640 500 ${_right} --template 32)
vsr_cli_test(vsr-match.bad-dog RC 1 STDERR "outer window 10 must be larger than the inner window 14"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 640 500 ${_right} --dog 14,10)
vsr_cli_test(vsr-match.not-an-image RC 1 STDERR "could not be decoded"
  COMMAND $<TARGET_FILE:vsr-match> ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake 10 10 ${_right})
# The first half of a JPEG: OpenCV alone decodes it (grey below the cut) and the match is wrong.
vsr_cli_test(vsr-match.truncated-jpeg RC 1
  STDERR "aloeL_half\\.jpg' is truncated: the JPEG ends inside the scan data, with no EOI marker"
  HALF_OF ${_left} ${_out}/aloeL_half.jpg
  COMMAND $<TARGET_FILE:vsr-match> ${_out}/aloeL_half.jpg 400 300 ${_right})
vsr_cli_test(vsr-match.usage RC 2 STDERR "IMAGE is required|required"
  COMMAND $<TARGET_FILE:vsr-match> ${_left} 10)

# vsr-correlator-demo: the correlator on a panned photograph runs to the end and writes its report.
vsr_cli_test(vsr-correlator-demo.report RC 0 STDOUT "tracked 20 frames: mean error 0\\.[0-9]+ px"
  FILE ${_out}/correlator-demo/summary.json
  COMMAND $<TARGET_FILE:vsr-correlator-demo> --out ${_out}/correlator-demo --frames 20)

# vsr-demo: the main job, the simulated traverse to the ledge, reaches it and says where the
# report is (exit status 0 only when the goals are met).
vsr_cli_test(vsr-demo.report RC 0
  STDOUT "ledge-8m \\(default\\): REACHED.*final range 1\\.[0-9]+ m true.*report: .*/demo/report\\.md"
  FILE ${_out}/demo/trajectory.png
  COMMAND $<TARGET_FILE:vsr-demo> --out ${_out}/demo -q)

# vsr-bench: each subcommand that needs no other process runs once (--quick) and prints its
# ratio table; the numbers themselves are for people on a quiet machine, not for assertions.
if(TARGET vsr-bench)
  vsr_cli_test(vsr-bench.correlator-quick RC 0
    STDOUT "search 128x120 vs OpenCV NCC \\(best kernel\\) +[0-9.]+x +goal >= 10.00"
    COMMAND $<TARGET_FILE:vsr-bench> correlator --quick)
  vsr_cli_test(vsr-bench.stereo-quick RC 0
    STDOUT "range cycle 128x120 \\(front end \\+ search\\) vs dense StereoBM +[0-9.]+x"
    COMMAND $<TARGET_FILE:vsr-bench> stereo --quick)
  vsr_cli_test(vsr-bench.unknown-subcommand RC 2 STDERR "unknown subcommand 'nosuch'"
    COMMAND $<TARGET_FILE:vsr-bench> nosuch)
endif()

# Hardening (docs/reliability.md). A configuration file whose map has a key that is not a name
# is a configuration error naming the file and the place, not an internal error.
set(_guard "${_out}/guard")
vsr_write_if_changed(${_out}/key_not_a_name.yaml "{[a, b]: 1}\n")
vsr_write_if_changed(${_out}/section_key_not_a_name.yaml "drive: {[a, b]: 1}\n")
set(_cube "${VSR_VISP_IMAGES_DIR}/cube")
set(_key_error "key_not_a_name\\.yaml:1: field '<root>' has a key that is not a name \\(a list at line 1, column 2\\)")
vsr_cli_test(vsr-track.config-key-not-a-name RC 1 STDERR "${_key_error}" NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.000[0-2].pgm
          --config ${_out}/key_not_a_name.yaml)
vsr_cli_test(vsr-sim.run-config-key-not-a-name RC 1 STDERR "${_key_error}"
  NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-sim> run ${PROJECT_SOURCE_DIR}/data/scenarios/ledge_8m.yaml -q
          --config ${_out}/key_not_a_name.yaml)
# The device programs read their sections before they serve (an unused loopback domain).
vsr_cli_test(vsr-drive.config-key-not-a-name RC 1 STDERR "${_key_error}" NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-drive> --domain 231 --namespace clitest
          --config ${_out}/key_not_a_name.yaml)
vsr_cli_test(vsr-drive.config-section-key-not-a-name RC 1
  STDERR "section_key_not_a_name\\.yaml:1: field 'drive' has a key that is not a name \\(a list at line 1, column 9\\)"
  NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-drive> --domain 231 --namespace clitest
          --config ${_out}/section_key_not_a_name.yaml)
# A misspelt section is refused, not ignored; a folder is not a configuration file.
vsr_write_if_changed(${_out}/misspelt_section.yaml "driv:\n  max_speed: 0.05\n")
vsr_cli_test(vsr-drive.config-misspelt-section RC 1
  STDERR "misspelt_section\\.yaml:1: unknown field 'driv' \\(allowed: drive, pantilt, kinematic\\)"
  COMMAND $<TARGET_FILE:vsr-drive> --domain 231 --namespace clitest
          --config ${_out}/misspelt_section.yaml)
vsr_cli_test(vsr-track.config-is-a-folder RC 1 STDERR "is a folder, not a YAML file"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.000[0-2].pgm --config ${_out})
vsr_cli_test(vsr-pantilt.config-key-not-a-name RC 1 STDERR "${_key_error}"
  NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-pantilt> --domain 231 --namespace clitest
          --config ${_out}/key_not_a_name.yaml)

# Outputs never replace inputs: each command is refused (exit 1, the input named) and the input
# keeps its bytes. The inputs are made at test time: copies of Debian images, a capture set from
# vsr-make-captures.
vsr_cli_test(vsr-track.out-is-a-frame RC 1
  STDERR "output '[^']*/track_out/f0\\.jpg' would replace the input '[^']*/track_out/f0\\.jpg'"
  CLEAN ${_guard}/track_out
  COPY "${_left}>${_guard}/track_out/f0.jpg" "${_left}>${_guard}/track_out/f1.jpg"
  UNCHANGED ${_guard}/track_out/f0.jpg
  COMMAND $<TARGET_FILE:vsr-track> --init 640,500 ${_guard}/track_out/f0.jpg
          ${_guard}/track_out/f1.jpg --out ${_guard}/track_out/f0.jpg)
# The frames are named as vsr-track names its overlays, so writing them would replace them.
vsr_cli_test(vsr-track.overlay-is-the-frame-folder RC 1
  STDERR "output folder '[^']*/ovsame' is the input folder '[^']*/ovsame'"
  CLEAN ${_guard}/ovsame
  COPY "${_cube}/image.0000.pgm>${_guard}/ovsame/frame_00000.png"
       "${_cube}/image.0001.pgm>${_guard}/ovsame/frame_00001.png"
       "${_cube}/image.0002.pgm>${_guard}/ovsame/frame_00002.png"
  UNCHANGED ${_guard}/ovsame/frame_00000.png ${_guard}/ovsame/frame_00001.png
            ${_guard}/ovsame/frame_00002.png
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_guard}/ovsame --overlay ${_guard}/ovsame)
vsr_cli_test(vsr-match.surface-is-the-reference RC 1
  STDERR "output '[^']*/match/ref\\.jpg' would replace the input '[^']*/match/ref\\.jpg'"
  CLEAN ${_guard}/match
  COPY "${_left}>${_guard}/match/ref.jpg"
  UNCHANGED ${_guard}/match/ref.jpg
  COMMAND $<TARGET_FILE:vsr-match> ${_guard}/match/ref.jpg 640 500 ${_right}
          --surface ${_guard}/match/ref.jpg)
vsr_cli_test(vsr-calibrate.output-is-the-manifest RC 1
  STDERR "output '[^']*/cap_manifest/manifest\\.yaml' would replace the input '[^']*/cap_manifest/manifest\\.yaml'"
  CLEAN ${_guard}/cap_manifest
  PRE $<TARGET_FILE:vsr-make-captures> ${_guard}/cap_manifest
  UNCHANGED ${_guard}/cap_manifest/manifest.yaml
  COMMAND $<TARGET_FILE:vsr-calibrate> ${_guard}/cap_manifest -o ${_guard}/cap_manifest/manifest.yaml
          -q)
vsr_cli_test(vsr-calibrate.plot-is-a-capture-image RC 1
  STDERR "output '[^']*/cap_plot/t01_left\\.jpg' would replace the input '[^']*/cap_plot/t01_left\\.jpg'"
  CLEAN ${_guard}/cap_plot
  PRE $<TARGET_FILE:vsr-make-captures> ${_guard}/cap_plot
  UNCHANGED ${_guard}/cap_plot/t01_left.jpg ${_guard}/cap_plot/manifest.yaml
  COMMAND $<TARGET_FILE:vsr-calibrate> ${_guard}/cap_plot -o ${_guard}/cap_plot_calib.yaml
          --plot ${_guard}/cap_plot/t01_left.jpg -q)
vsr_cli_test(vsr-track-eval.two-outputs-one-file RC 1 STDERR "are the same file"
  COMMAND $<TARGET_FILE:vsr-track-eval> --per-set 1 --frames 2 --sets pan_tilt
          --table ${_guard}/eval.md --json-out ${_guard}/../guard/eval.md)

# Numbers on the command line are finite and within their range; a bad command line exits 2 in
# every program (CLI11's own codes never reach the shell).
vsr_cli_test(vsr-range.nan-coordinate RC 2 STDERR "X: 'nan' is not a number within -1e\\+06 \\.\\. 1e\\+06"
  COMMAND $<TARGET_FILE:vsr-range> ${_left} ${_right} nan 300)
vsr_cli_test(vsr-dds.drive-rate-zero RC 2 STDERR "--rate: '0' is not a number within 0\\.1 \\.\\. 1000"
  COMMAND $<TARGET_FILE:vsr-dds> drive 0.1 0 --rate 0)
vsr_cli_test(vsr-dds.drive-for-nan RC 2 STDERR "--for: 'nan' is not a number within 0 \\.\\. 86400"
  COMMAND $<TARGET_FILE:vsr-dds> drive 0.1 0 --for nan)
vsr_cli_test(vsr-drive.unknown-flag RC 2 STDERR "--no-such-flag"
  COMMAND $<TARGET_FILE:vsr-drive> --no-such-flag)
vsr_cli_test(vsr-sim.run-max-time-nan RC 1
  STDERR "run option max_time = nan s is outside 0 \\.\\. 1e\\+06 s" NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-sim> run ${PROJECT_SOURCE_DIR}/data/scenarios/ledge_8m.yaml -q
          --no-plots --max-time nan)
vsr_cli_test(vsr-sim.run-max-time-negative RC 1
  STDERR "run option max_time = -5 s is outside 0 \\.\\. 1e\\+06 s"
  COMMAND $<TARGET_FILE:vsr-sim> run ${PROJECT_SOURCE_DIR}/data/scenarios/ledge_8m.yaml -q
          --no-plots --max-time -5)
# An output folder that cannot be made (its parent is a file) is the user's problem, not an
# internal error.
vsr_write_if_changed(${_out}/a_file "not a folder\n")
vsr_cli_test(vsr-sim.run-out-under-a-file RC 1 STDERR "filesystem error" NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-sim> run ${PROJECT_SOURCE_DIR}/data/scenarios/ledge_8m.yaml -q
          --no-plots --max-time 0.5 --out ${_out}/a_file/sub)
# A size-like option with no upper bound would allocate without one (a 100000 px radius grew
# vsr-track past 12 GB): refused, naming the option and its range.
vsr_write_if_changed(${_out}/huge_radius.yaml "track: {foveal: {radius: 100000}}\n")
vsr_cli_test(vsr-track.config-huge-radius RC 1
  STDERR "foveal\\.radius = 100000 is outside \\[1, 64\\]" NOT_STDERR "internal error"
  COMMAND $<TARGET_FILE:vsr-track> --init 192,144 ${_cube}/image.000[0-2].pgm
          --config ${_out}/huge_radius.yaml)
# vsr-sim render writes into --out only: a prefix that is a path is refused before anything is
# rendered.
vsr_cli_test(vsr-sim.render-prefix-is-a-path RC 2 STDERR "is a path; give a file name prefix"
  COMMAND $<TARGET_FILE:vsr-sim> render ${PROJECT_SOURCE_DIR}/data/scenarios/ledge_8m.yaml
          -o ${_out}/render_prefix --frames 1 --prefix ../../x_)
