# lamas on Debian 12 with Debian's Fast DDS 2.9.1, in two stages (issue 10):
#   build    scripts/setup.sh's Debian packages (their own layer, reused after a
#            source change), a Release build of the five programs only, and
#            `cmake --install` into the staging prefix /opt/lamas;
#   runtime  the runtime packages only (the .deb's Depends, i.e. the packages of
#            the shared libraries the programs link, found by dpkg-shlibdeps;
#            fastdds-tools for `fastdds discovery`, openssl for make_certs.sh)
#            and the installed tree copied to /usr/local: /usr/local/bin/lamas*,
#            /usr/local/share/lamas/{profiles,security,games,interop}.
# The programs find their profiles relative to themselves
# (<exe dir>/../share/lamas/profiles), so the prefix may move.
#
#   docker build -f deploy/Dockerfile -t lamas .        # from the repository root
#   docker compose -f deploy/docker-compose.yml up --scale walker=8
FROM debian:12 AS build

ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src/lamas
# Packages first: this layer depends on the package list alone.
COPY scripts/setup.sh scripts/install_missing.sh scripts/
RUN LAMAS_SETUP_PACKAGES_ONLY=1 scripts/setup.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /tmp/build -DCMAKE_BUILD_TYPE=Release -DLAMAS_WITH_CYCLONE=OFF \
 && cmake --build /tmp/build -j"$(nproc)" --target lamas lamas-store lamas-referee lamas-agent lamas-walker \
 && cmake --install /tmp/build --prefix /opt/lamas --strip

FROM debian:12 AS runtime
# apt-get clean: the base image made by debootstrap (scripts/compose_test.sh)
# keeps the downloaded .debs and apt's caches, 94 MB here.

ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libprotobuf32 libstdc++6 libgcc-s1 libc6 \
      libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0 \
      fastdds-tools openssl \
 && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY --from=build /opt/lamas/ /usr/local/
RUN test -f /usr/local/share/lamas/profiles/loopback.xml && lamas games >/dev/null

WORKDIR /data
CMD ["lamas", "--help"]
