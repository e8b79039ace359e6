# One INTERFACE target that every VoxLab target links for its warning flags.
add_library(voxlab_warnings INTERFACE)
target_compile_options(voxlab_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>)
if(VOXLAB_WERROR)
  target_compile_options(voxlab_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
