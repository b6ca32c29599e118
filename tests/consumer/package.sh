#!/usr/bin/env bash
# The Debian package that stands in for libglew2.2, made and inspected without
# installing it: a tree configured for /usr builds libGLEW alone, cpack makes the
# package, and dpkg-deb -I, -c and -x show its fields, files and library.
# package.sh SOURCE_DIR WORK_DIR ABI_CHECK ORACLE
set -euo pipefail
source=$1 work=$2 abi_check=$3 oracle=$4
rm -rf "$work" && mkdir -p "$work"
fail() { echo "package: error: $*"; exit 1; }

# CMAKE_SKIP_INSTALL_ALL_DEPENDENCY: cpack then builds nothing beyond libGLEW.
cmake -S "$source" -B "$work/build" -DCMAKE_INSTALL_PREFIX=/usr -DBUILD_TESTING=OFF \
      -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON >/dev/null
cmake --build "$work/build" --target GLEW -j2 >/dev/null
(cd "$work/build" && cpack -G DEB >/dev/null)
deb=$(ls "$work"/build/libglew2.2-glgen_*.deb)
echo "package: $(basename "$deb")"

fields=$(dpkg-deb -I "$deb")
# What the packages depending on libglew2.2 ask for: the installed version
# exactly (glew-utils, libglew-dev), else Debian 12's.
version=$(dpkg-query -W -f='${Version}' libglew2.2 2>/dev/null || true)
for want in "Package: libglew2.2-glgen" "Provides: libglew2.2 (= ${version:-2.2.0-4+b1})" "Replaces: libglew2.2" \
            "Conflicts: libglew2.2" "Depends: libc6"; do
  grep -q "^ $want" <<<"$fields" || fail "$deb: no field '$want' in:"$'\n'"$fields"
done

multiarch=$(gcc -print-multiarch)
files=$(dpkg-deb -c "$deb" | awk '{$1 = $2 = $3 = $4 = $5 = ""; sub(/^ +/, ""); print}')
for want in "./usr/lib/$multiarch/libGLEW.so.2.2.0" \
            "./usr/lib/$multiarch/libGLEW.so.2.2 -> libGLEW.so.2.2.0" \
            "./usr/lib/$multiarch/libGLEW.so.2 -> libGLEW.so.2.2"; do
  grep -qxF "$want" <<<"$files" || fail "$deb: holds no '$want'; it holds:"$'\n'"$files"
done
# Only the runtime: headers and the development link belong to libglew-dev's place.
if grep -E "include/|libGLEW\.so ->|\.a$|bin/" <<<"$files"; then
  fail "$deb: holds more than the runtime library"
fi

dpkg-deb -x "$deb" "$work/root"
python3 "$abi_check" "$work/root/usr/lib/$multiarch/libGLEW.so.2.2.0" "$oracle" libGLEW.so.2.2
echo "package: fields and files as a stand-in for libglew2.2 needs"
