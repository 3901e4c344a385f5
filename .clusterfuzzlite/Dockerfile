# ClusterFuzzLite / OSS-Fuzz build image. The base builder provides clang and
# $CC $CXX $CFLAGS $CXXFLAGS $LIB_FUZZING_ENGINE $OUT; the rest comes from
# the distribution's packages.
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends cmake libcgal-dev libgmp-dev libmpfr-dev \
    libcli11-dev libfmt-dev nlohmann-json3-dev libpng-dev libboost-dev zip
COPY . $SRC/polyaudit
WORKDIR $SRC/polyaudit
COPY .clusterfuzzlite/build.sh $SRC/
