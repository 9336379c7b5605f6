# lamas on Debian 12 with Debian's Fast DDS 2.9.1 (issue 4, Deployment).
# The image installs exactly the packages of scripts/setup.sh by running it
# (so the two never drift), builds Release, and puts the lamas executables on
# PATH with the DDS profiles where they look for them
# (<exe dir>/../share/lamas/profiles, common/dds/profile.hpp).
#
#   docker build -f deploy/Dockerfile -t lamas .        # from the repository root
#   docker compose -f deploy/docker-compose.yml up --scale walker=8
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src/lamas
COPY . .
RUN rm -rf build \
 && scripts/setup.sh \
 && install -m 0755 build/bin/lamas build/bin/lamas-referee build/bin/lamas-store \
      build/bin/lamas-agent build/bin/lamas-walker /usr/local/bin/ \
 && install -d /usr/local/share/lamas/profiles \
 && install -m 0644 deploy/profiles/*.xml /usr/local/share/lamas/profiles/ \
 && rm -rf build /var/lib/apt/lists/*

WORKDIR /data
CMD ["lamas", "--help"]
