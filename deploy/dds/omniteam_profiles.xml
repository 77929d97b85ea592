<?xml version="1.0" encoding="UTF-8"?>
<!--
  omniteam DDS profiles (Fast DDS 2.9 XML). Loaded by common/dds (omni::dds::Participant) from
  $OMNI_DDS_PROFILES, an installed share/omniteam/dds/, or this file in the source tree.

  Participant profiles, one per domain kind (common/dds/domains.hpp):
    omni.robot  robot domain: shared memory for the data, UDPv4 on 127.0.0.1 for discovery
                (unicast to the local participants, no multicast). Nothing leaves the host.
    omni.robot.images
                the same with a large shared-memory segment, for the writers of camera/image.
    omni.field  field domain (simulation): as omni.robot, since the simulation runs on one host.
    omni.team   team domain: Fast DDS's built-in transports (UDPv4 on every interface with
                multicast discovery, plus shared memory between participants on one host): the WLAN.

  Every participant announces itself 20 times at 100 ms, then every second (Fast DDS: 5 times,
  then every 3 s). Announcements are best effort; under the start-up load of a simulated match
  (tens of processes on two cores) a few were lost, and two participants then met up to 3 s late,
  12 s of simulated time in which a robot had no referee state.

  Writer and reader profiles, one of each per topic, named after the topic. They must agree with
  the topic table in common/dds/topics.cpp, which explains the choices; omni::dds refuses to create
  an entity whose profile disagrees, and test_dds_config checks the whole file. Tuning that the
  table does not cover (memory policies, resource limits) may be added here freely.

  Every profile turns data sharing off. Fast DDS 2.9 enables it by itself for plain bounded types
  (sim/tick, robot/drive, referee/state, ...), and its data-sharing listener was seen spinning
  forever at 100 % CPU in this stack's tests, so that deleting the reader never returned.
  Shared memory still carries the data (the SHM transport), with one copy more.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
    <profiles>
        <transport_descriptors>
            <!-- A participant writes into its own shared-memory segment, and Fast DDS commits
                 all of it in /dev/shm. The small messages of a robot need no more than the
                 512 KiB default; writers of camera/image get 16 MiB, room for a dozen 0.9 MB
                 frames in flight (measured: 0.9 MB at 50 Hz to two readers, 250 of 250 frames
                 arrive through 16 MiB, about 190 of 250 through 512 KiB). -->
            <transport_descriptor>
                <transport_id>omni.shm</transport_id>
                <type>SHM</type>
                <segment_size>524288</segment_size>
            </transport_descriptor>
            <transport_descriptor>
                <transport_id>omni.shm.images</transport_id>
                <type>SHM</type>
                <segment_size>16777216</segment_size>
            </transport_descriptor>
            <!-- Loopback only; the peers range covers the participants one host runs on a
                 domain (six services, tools, tests). -->
            <transport_descriptor>
                <transport_id>omni.udp.loopback</transport_id>
                <type>UDPv4</type>
                <interfaceWhiteList>
                    <address>127.0.0.1</address>
                </interfaceWhiteList>
                <maxInitialPeersRange>32</maxInitialPeersRange>
            </transport_descriptor>
        </transport_descriptors>

        <participant profile_name="omni.robot">
            <rtps>
                <name>omniteam robot domain</name>
                <useBuiltinTransports>false</useBuiltinTransports>
                <userTransports>
                    <transport_id>omni.shm</transport_id>
                    <transport_id>omni.udp.loopback</transport_id>
                </userTransports>
                <builtin>
                    <discovery_config>
                        <leaseAnnouncement>
                            <sec>1</sec>
                        </leaseAnnouncement>
                        <initialAnnouncements>
                            <count>20</count>
                            <period>
                                <nanosec>100000000</nanosec>
                            </period>
                        </initialAnnouncements>
                    </discovery_config>
                    <!-- An explicit unicast list keeps Fast DDS from opening its default
                         multicast discovery sockets; the port is the standard one. -->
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

        <participant profile_name="omni.robot.images">
            <rtps>
                <name>omniteam robot domain, image writer</name>
                <useBuiltinTransports>false</useBuiltinTransports>
                <userTransports>
                    <transport_id>omni.shm.images</transport_id>
                    <transport_id>omni.udp.loopback</transport_id>
                </userTransports>
                <builtin>
                    <discovery_config>
                        <leaseAnnouncement>
                            <sec>1</sec>
                        </leaseAnnouncement>
                        <initialAnnouncements>
                            <count>20</count>
                            <period>
                                <nanosec>100000000</nanosec>
                            </period>
                        </initialAnnouncements>
                    </discovery_config>
                    <!-- An explicit unicast list keeps Fast DDS from opening its default
                         multicast discovery sockets; the port is the standard one. -->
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

        <participant profile_name="omni.field">
            <rtps>
                <name>omniteam field domain</name>
                <useBuiltinTransports>false</useBuiltinTransports>
                <userTransports>
                    <transport_id>omni.shm</transport_id>
                    <transport_id>omni.udp.loopback</transport_id>
                </userTransports>
                <builtin>
                    <discovery_config>
                        <leaseAnnouncement>
                            <sec>1</sec>
                        </leaseAnnouncement>
                        <initialAnnouncements>
                            <count>20</count>
                            <period>
                                <nanosec>100000000</nanosec>
                            </period>
                        </initialAnnouncements>
                    </discovery_config>
                    <!-- An explicit unicast list keeps Fast DDS from opening its default
                         multicast discovery sockets; the port is the standard one. -->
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

        <participant profile_name="omni.team">
            <rtps>
                <name>omniteam team domain</name>
                <builtin>
                    <discovery_config>
                        <leaseAnnouncement>
                            <sec>1</sec>
                        </leaseAnnouncement>
                        <initialAnnouncements>
                            <count>20</count>
                            <period>
                                <nanosec>100000000</nanosec>
                            </period>
                        </initialAnnouncements>
                    </discovery_config>
                </builtin>
            </rtps>
        </participant>

        <!-- camera/image: raw frames, ~0.9 MB at 50 Hz; robot domain only -->
        <data_writer profile_name="camera/image">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="camera/image">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- vision/features: sensor stream -->
        <data_writer profile_name="vision/features">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="vision/features">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- robot/odometry: sensor stream -->
        <data_writer profile_name="robot/odometry">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="robot/odometry">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- robot/status: sensor stream -->
        <data_writer profile_name="robot/status">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="robot/status">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- robot/drive: reliable, newest only, 100 ms deadline for the watchdog -->
        <data_writer profile_name="robot/drive">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="robot/drive">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- world/model: derived stream, superseded every cycle -->
        <data_writer profile_name="world/model">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="world/model">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- team/intent: derived stream, superseded every cycle -->
        <data_writer profile_name="team/intent">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="team/intent">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- team/mates: newest per (team, robot); stale after 1 s -->
        <data_writer profile_name="team/mates">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <lifespan><duration><sec>1</sec><nanosec>0</nanosec></duration></lifespan>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="team/mates">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>BEST_EFFORT</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <lifespan><duration><sec>1</sec><nanosec>0</nanosec></duration></lifespan>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- referee/state: late joiners get the current game state -->
        <data_writer profile_name="referee/state">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="referee/state">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- sim/tick: lockstep clock: no tick lost, late joiners get the current one -->
        <data_writer profile_name="sim/tick">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="sim/tick">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- system/health: newest report per (team, robot, process), also for late monitors -->
        <data_writer profile_name="system/health">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="system/health">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- camera/sim_features: the simulated camera inside a robot: no frame lost in lockstep -->
        <data_writer profile_name="camera/sim_features">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="camera/sim_features">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- sim/sensing: every robot's simulated camera, one instance per robot -->
        <data_writer profile_name="sim/sensing">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="sim/sensing">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- sim/boards: the emulated boards' ptys, also for robot servers started late -->
        <data_writer profile_name="sim/boards">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="sim/boards">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- sim/truth: ground truth of every tick for the experiment tools -->
        <data_writer profile_name="sim/truth">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="sim/truth">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- arbiter/call: the simulated referee's decisions for omni-refbox --auto -->
        <data_writer profile_name="arbiter/call">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="arbiter/call">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- sim/control: ball and robot placements for the simulator -->
        <data_writer profile_name="sim/control">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="sim/control">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>VOLATILE</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
        <!-- arbiter/report: the match statistics so far -->
        <data_writer profile_name="arbiter/report">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_writer>
        <data_reader profile_name="arbiter/report">
            <topic>
                <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
            </topic>
            <qos>
                <reliability><kind>RELIABLE</kind></reliability>
                <durability><kind>TRANSIENT_LOCAL</kind></durability>
                <data_sharing><kind>OFF</kind></data_sharing>
            </qos>
        </data_reader>
    </profiles>
</dds>
