# Sourced by the build scripts: the compiler cache's settings and one configure step.
# `configure DIR ARGS...` configures $here into DIR with Ninja, the cache as launcher when
# ccache is installed, and ARGS.

# paths below the checkout hash as relative ones, so another clone hits the same cache;
# builds with debug info also hash the build folder's absolute path unless told not to
export CCACHE_BASEDIR="$here"
export CCACHE_NOHASHDIR=1
# the tests' precompiled headers: a new build folder makes them anew (new times, the same
# content), which must not stop ccache from reusing what the headers' users compiled to
export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime

configure() {
  local dir=$1
  shift
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # a folder configured for another generator (Unix Makefiles, before) starts afresh
  if [[ -f $dir/CMakeCache.txt ]] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$dir/CMakeCache.txt"; then
    rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
  fi
  cmake -G Ninja -S "$here" -B "$dir" "${launcher[@]}" "$@" >/dev/null
}
