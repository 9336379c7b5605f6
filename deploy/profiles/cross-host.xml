<?xml version="1.0" encoding="UTF-8"?>
<!--
  lamas DDS profile TEMPLATE for a few fixed hosts without a Discovery Server:
  unicast discovery to an explicit list of peers, no multicast.

  Before use, replace the two placeholder peers 192.0.2.10 and 192.0.2.11
  (RFC 5737 documentation addresses, they reach nothing) with the IPv4
  addresses of every host that runs lamas processes (this host included, or
  add 127.0.0.1 for local peers), one <locator> each. A peer without a port
  stands for participant ids 0..maxInitialPeersRange-1 of the domain on that
  host (UDP port 7410 + 250 * domain + 2 * id), so up to 32 processes per host.
  Optionally add the local interface address to interfaceWhiteList to keep
  DDS off other interfaces.

      LAMAS_DDS_PROFILE=/path/to/cross-host.xml lamas-dummy-walker ...

  Transport: UDPv4, between hosts and between the processes of one host (no
  shared memory: not safe against kill -9 in Fast DDS 2.9.1, loopback.xml). Leases as in loopback.xml (1 s, announced every 0.25 s).
  Socket buffers: 16 MiB asked for each UDP socket, as in loopback.xml
  (the kernel's net.core.rmem_max / wmem_max cap what it grants).
  Profile name: lamas_participant.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lamas_cross_host_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lamas_participant">
      <rtps>
        <name>lamas</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lamas_cross_host_udp</transport_id>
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
            <locator/>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>192.0.2.10</address>  <!-- PLACEHOLDER: host A -->
              </udpv4>
            </locator>
            <locator>
              <udpv4>
                <address>192.0.2.11</address>  <!-- PLACEHOLDER: host B -->
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
