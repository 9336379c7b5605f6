<?xml version="1.0" encoding="UTF-8"?>
<!--
  Eclipse Cyclone DDS 0.10 (Debian's cyclonedds) on the lamas loopback profile
  (deploy/profiles/loopback.xml: UDPv4 on 127.0.0.1, unicast discovery, no
  multicast, no SHM). Use it with
    CYCLONEDDS_URI=file:///usr/share/lamas/interop/cyclonedds-loopback.xml
  * Interface 127.0.0.1 and no multicast: the locators Cyclone announces are
    the only ones Fast DDS's interfaceWhiteList accepts.
  * Peers 127.0.0.1 without a port: Cyclone sends SPDP to the discovery ports
    of participant indices 0..MaxAutoParticipantIndex (7410 + 250 D + 2 i, the
    RTPS default mapping Fast DDS uses too). lamas launch starts about
    5 + walkers participants; loopback.xml expands its own peer to 32.
  * ParticipantIndex auto: Cyclone takes the lowest free index, so its port is
    one Fast DDS's initial peers (ids 0..31) already cover.
  * SPDPInterval 100 ms: Fast DDS 2.9.1 sometimes answers a participant that
    appears right after its own first announcement only at its next one; a
    fast announcement keeps a late reader from missing the first volatile
    samples (Ticks).
  * LeaseDuration 1 s as in loopback.xml, so a dead Cyclone peer goes as fast
    as a dead lamas process.
  No type or representation settings are needed: idlc's final types are
  XCDR1 on the wire, as fastddsgen 2.3.0's are, and Fast DDS 2.9.1 matches
  by type name (lamas::wire::Tick, ...), ignoring Cyclone's type information.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <SPDPInterval>100ms</SPDPInterval>
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
