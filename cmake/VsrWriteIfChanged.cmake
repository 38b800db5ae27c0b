# vsr_write_if_changed(<path> <content>): writes <content> to <path> only when it differs from
# what the file holds. Generated sources and headers keep their time stamp when a configure run
# produces the same text, so the build does not recompile what includes them.
function(vsr_write_if_changed path content)
  set(_tmp "${path}.tmp")
  file(WRITE "${_tmp}" "${content}")
  file(COPY_FILE "${_tmp}" "${path}" ONLY_IF_DIFFERENT)
  file(REMOVE "${_tmp}")
endfunction()
