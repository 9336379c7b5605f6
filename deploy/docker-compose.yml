# The networked lamas topology of `lamas launch` (issue 4, design.md section 2)
# as containers on one bridge network, discovering each other through a
# Fast DDS Discovery Server (deploy/profiles/discovery-server.xml).
#
#   docker compose -f deploy/docker-compose.yml up --build --scale walker=8
#
# Every lamas service's command is exactly the command line `lamas launch`
# gives that role (tests/net/compose_test.cpp checks it against
#   lamas launch --dry-run --domain 0 --run gg1 --walkers 8 --episodes 1000 --out /data/out
#                --profile /usr/local/share/lamas/profiles/discovery-server.xml
#                --metrics-port 9464 --metrics-address 0.0.0.0;
# every walker container takes the first walker's metrics port, 9468).
# Any number of walkers works, 0 included (`--scale walker=N`), and the count
# may change during the run: step 0 starts with whichever walkers are there
# after the referee's start grace (2 s), the store reassigns dummy states as
# walkers join and leave, and in lockstep it computes the dummies itself while
# no walker is live, so the table is the in-process one whatever N is. The run
# is named `gg1` (its DDS partition): another run on the same domain needs
# another --run. The outputs land in deploy/out/ (LAMAS_OUT=DIR: in DIR); the
# DDS domain is 0 (LAMAS_DOMAIN=N: N). The network is internal: the containers
# reach each other and nothing else. scripts/compose_test.sh runs this file in
# real containers (deploy/README.md, The compose test).
# Prometheus metrics: each service serves http://<service>:<port>/metrics on
# the lamas network (store 9464, referee 9465, agent-0 9466, agent-1 9467,
# every walker 9468); deploy/README.md has a scrape configuration.
version: "2.4"

x-lamas: &lamas
  image: lamas:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  environment:
    ROS_DISCOVERY_SERVER: "discovery:11811"
  networks: [lamas]
  restart: on-failure
  depends_on: [discovery]
  # Fast DDS resolves ROS_DISCOVERY_SERVER once, when the participant is made,
  # and a name it cannot resolve leaves the process without a server for good
  # ("Wrong domain name passed into the server's list"): wait until the
  # network's DNS knows `discovery` (at most 30 s, then exit 1 and be restarted).
  entrypoint: ["sh", "-c", "for i in $$(seq 300); do getent hosts discovery >/dev/null && exec \"$$@\"; sleep 0.1; done; echo \"$$0: discovery does not resolve\" >&2; exit 1", "lamas"]

services:
  discovery:
    <<: *lamas
    depends_on: []
    entrypoint: []
    command: ["fastdds", "discovery", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]

  store:
    <<: *lamas
    volumes: ["${LAMAS_OUT:-./out}:/data/out"]
    command: ["lamas-store", "--domain", "${LAMAS_DOMAIN:-0}", "--run", "gg1",
              "--dds-profile", "/usr/local/share/lamas/profiles/discovery-server.xml",
              "--checkpoint", "/data/out/store.ckpt",
              "--metrics-port", "9464", "--metrics-address", "0.0.0.0"]
    expose: ["9464"]

  referee:
    <<: *lamas
    volumes: ["${LAMAS_OUT:-./out}:/data/out"]
    command: ["lamas-referee", "--domain", "${LAMAS_DOMAIN:-0}", "--run", "gg1",
              "--dds-profile", "/usr/local/share/lamas/profiles/discovery-server.xml",
              "--mode", "lockstep",
              # the run: `lamas train`'s flags; those at their defaults are left out
              # (proposed, 1000 episodes, a 0.05, b 0, K 1, dummies max), as lamas launch does
              "--game", "gg1", "--seed", "1",
              "--out", "/data/out", "--resume-from", "/data/out/store.ckpt", "--quiet",
              "--metrics-port", "9465", "--metrics-address", "0.0.0.0"]
    expose: ["9465"]

  agent-0:
    <<: *lamas
    command: ["lamas-agent", "--domain", "${LAMAS_DOMAIN:-0}", "--run", "gg1",
              "--dds-profile", "/usr/local/share/lamas/profiles/discovery-server.xml",
              "--agent", "0", "--metrics-port", "9466", "--metrics-address", "0.0.0.0"]
    expose: ["9466"]

  agent-1:
    <<: *lamas
    command: ["lamas-agent", "--domain", "${LAMAS_DOMAIN:-0}", "--run", "gg1",
              "--dds-profile", "/usr/local/share/lamas/profiles/discovery-server.xml",
              "--agent", "1", "--metrics-port", "9467", "--metrics-address", "0.0.0.0"]
    expose: ["9467"]

  walker:
    <<: *lamas
    command: ["lamas-walker", "--domain", "${LAMAS_DOMAIN:-0}", "--run", "gg1",
              "--dds-profile", "/usr/local/share/lamas/profiles/discovery-server.xml",
              "--metrics-port", "9468", "--metrics-address", "0.0.0.0"]
    expose: ["9468"]

networks:
  lamas:
    internal: true        # no route out: the containers reach each other only
