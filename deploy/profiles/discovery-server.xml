<?xml version="1.0" encoding="UTF-8"?>
<!--
  lamas DDS profile for a Discovery Server (`fastdds discovery`): every
  participant is a CLIENT of the server, so discovery needs no multicast and
  works across hosts, containers and network namespaces.

  Start the server (server id 0, the first entry of ROS_DISCOVERY_SERVER):
      fastdds discovery -i 0 -l <server ip> -p 11811

  Profile "lamas_participant" (the default name): the server address comes
  from the environment, e.g.
      ROS_DISCOVERY_SERVER=10.0.0.5:11811            (several: "a:p;b:p", position = server id;
                                                      DNS names work, e.g. "ds:11811" in compose)
      LAMAS_DDS_PROFILE=/path/to/discovery-server.xml
  Fast DDS 2.9 turns a SIMPLE participant into a CLIENT when that variable is
  set (an explicit CLIENT in XML would ignore it), so this profile says SIMPLE;
  the property lamas.require_env makes lamas refuse to start without the
  variable instead of running isolated.

  Profile "lamas_participant_static_server": the server address is written
  below (RemoteServer, prefix of server id 0 = "DS" 00 "_EPROSIMA"); select it
  with LAMAS_DDS_PROFILE=lamas_participant_static_server@/path/to/discovery-server.xml.

  Both use UDPv4 on every interface, because peers may be on other hosts, and
  no shared memory (not safe against kill -9 in Fast DDS 2.9.1, loopback.xml); multicast is off (empty metatraffic unicast
  locator = every interface, default port, no multicast locator). Leases as
  in loopback.xml: a dead participant is dropped after 1 s.
  * Socket buffers: 16 MiB asked for each UDP socket, as in loopback.xml
    (the kernel's net.core.rmem_max / wmem_max cap what it grants).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lamas_ds_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>16777216</sendBufferSize>
        <receiveBufferSize>16777216</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lamas_participant">
      <rtps>
        <name>lamas</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lamas_ds_udp</transport_id>
        </userTransports>
        <propertiesPolicy>
          <properties>
            <property>
              <name>lamas.require_env</name>
              <value>ROS_DISCOVERY_SERVER</value>
            </property>
          </properties>
        </propertiesPolicy>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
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
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="lamas_participant_static_server">
      <rtps>
        <name>lamas</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lamas_ds_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <!-- the server's address and port (fastdds discovery -l/-p) -->
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration>
              <sec>1</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
