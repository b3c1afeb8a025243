# Warnings, floating-point rules and sanitizers for emonav's own targets (never forced on a consumer).

# emonav_set_target_options(target): warnings (errors with EMONAV_WERROR), and no contraction of a*b+c
# into fused multiply-adds, so that the simulator's bit-identical outputs do not change with a target that
# has FMA instructions (GCC contracts by default wherever the instruction set allows it).
function(emonav_set_target_options target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off)
    if(EMONAV_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

if(EMONAV_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "EMONAV_SANITIZE needs GCC or Clang")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
