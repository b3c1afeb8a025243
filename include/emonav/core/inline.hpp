#pragma once

/// \file
/// How emonav's algorithm core is built: header-only or compiled once.
///
/// The definitions of the core (the files under `emonav/<module>/impl/`) are declared `EMONAV_INLINE`.
///
/// - Header-only (the default, what `emonav::core` and `pkg-config emonav-core` give): `EMONAV_INLINE` is
///   `inline` and every public header ends by including its definitions. Nothing to link but Eigen.
/// - Compiled (`EMONAV_COMPILED` defined): `EMONAV_INLINE` is empty, the public headers only declare, and the
///   definitions live once in the library `emonav::core_compiled` (libemonav_core_compiled). The compiled
///   parts (`emonav::io`, `emonav::safety`, `emonav::emonav`, `emonav::sim`) are built this way and pass
///   `EMONAV_COMPILED` on to whoever links them (CMake usage requirements; the Cflags of `pkg-config
///   emonav`), so a target never sees both modes.
///
/// Build one program in one mode: a program that links `emonav::emonav` in one target and compiles the core
/// header-only in another holds two copies of the same functions (the same code; formally an ODR breach).

#if defined(EMONAV_COMPILED)
#define EMONAV_INLINE
#else
#define EMONAV_INLINE inline
#endif
