<?xml version="1.0" encoding="UTF-8"?>
<!--
  lamas default DDS profile (design.md section 3): every process on this host,
  nothing leaves loopback, no multicast.
  * Transport: UDPv4 bound to 127.0.0.1 (interfaceWhiteList), for discovery
    and user data. The builtin transports are off, so nothing else is opened.
  * No shared memory, although design.md section 3 names SHM + UDPv4: Fast
    DDS 2.9.1's SHM transport is not safe against kill -9. A process killed
    while it pushes into a peer's port dies holding that port's interprocess
    mutex; every later push to the port waits a second for the mutex and
    fails, and the peer stays deaf or crawls (about 2 s per lockstep step).
    Store-and-walker SIGKILL runs beside two CPU hogs: 4 of 148 SHM
    runs stalled or crawled, none of 98 over UDP (docs/reliability-figures.md).
    UDP costs 7-13% of lockstep steps per second. loopback-shm.xml is
    this profile with SHM, for runs nothing kills.
  * Socket buffers: 16 MiB asked for each UDP socket (the kernel grants at
    most net.core.rmem_max / wmem_max, doubled). A store publishes its whole
    table to every reader in one burst (4.2 MB on the 16x16 grid); the
    default 208 KiB receive buffer dropped 39% of the run's datagrams there
    and every drop waited for a repair: lamas launch warns when the kernel's
    cap is below the burst (docs/dds-figures.md, "Socket buffers").
  * Discovery: unicast only. The custom metatraffic unicast locator replaces
    the multicast one; the initial peer 127.0.0.1 without a port expands to
    participant ids 0..maxInitialPeersRange-1 on this domain, so up to 32
    processes per host find each other (the Fast DDS default is 4).
  * Liveliness: a participant that dies is dropped after its 1 s lease
    (announced every 0.25 s, four chances); the default 20 s is too slow for
    recovery (issue 5: a dead process is noticed in about a second).
  Profile name: lamas_participant (common/dds/profile.hpp). Use it with
  LAMAS_DDS_PROFILE=/path/to/loopback.xml or the services' dds-profile flag;
  it is also the default when neither is given.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lamas_loopback_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lamas_participant">
      <rtps>
        <name>lamas</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lamas_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>1</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
