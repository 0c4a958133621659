<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 transport profile for a vehicle tether: thin (100 kbit/s .. 1 Mbit/s), lossy,
  without multicast. The tether flag of `gyrocompass run` (or dds.profile: tether) puts this
  profile ahead of CYCLONEDDS_URI, so anything given there overrides it (an interface pin, tracing, more
  peers); without gyrocompass, point CYCLONEDDS_URI at this file. Reasons and the measured tether
  budget: docs/tether.md.

  Environment (Cyclone expands ${VAR:-default} in the configuration):
    GYROCOMPASS_PEERS  unicast discovery peers: hosts or host:port separated by commas, e.g.
                       "localhost,topside" on the vehicle (localhost reaches onboard readers in
                       other processes), "vehicle" on the topside; default localhost
  Ports (domain d, participant index i in 0..MaxAutoParticipantIndex): discovery 7410 + 250 d + 2 i,
  user data 7411 + 250 d + 2 i, UDP. Open them on the tether firewall.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <!-- No multicast on the tether; discovery goes to the peers below. -->
      <AllowMulticast>false</AllowMulticast>
      <!-- Below a 1500 B MTU less IP/UDP headers: no IP fragmentation, a lost packet costs one
           sample, not a whole fragmented message. -->
      <MaxMessageSize>1400B</MaxMessageSize>
      <MaxRexmitMessageSize>1400B</MaxRexmitMessageSize>
      <FragmentSize>1300B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Every peer without a port is probed on each index: few participants per host. -->
      <MaxAutoParticipantIndex>4</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="${GYROCOMPASS_PEERS:-localhost}"/>
      </Peers>
      <!-- Rides out tether dropouts of up to 30 s without losing the remote participants. -->
      <LeaseDuration>30s</LeaseDuration>
      <!-- SPDP re-announcement: how soon a participant dropped during a long outage is found
           again; each round costs one ~300 B message per peer and index. -->
      <SPDPInterval>15s</SPDPInterval>
    </Discovery>
    <Internal>
      <!-- Writer history cache: 500 kB by default is ~40 s of backlog at 100 kbit/s; keep the
           queue to about a second of link time so that old data is dropped, not queued. -->
      <Watermarks>
        <WhcLow>4kB</WhcLow>
        <WhcHigh>16kB</WhcHigh>
        <WhcHighInit>8kB</WhcHighInit>
      </Watermarks>
      <!-- Retransmissions: cap what one NACK may queue, so that a burst of repairs cannot hold
           the link for seconds. -->
      <MaxQueuedRexmitBytes>16kB</MaxQueuedRexmitBytes>
      <BurstSize>
        <MaxRexmit>8kB</MaxRexmit>
      </BurstSize>
      <!-- Repair a lost sample before the next one (100 ms at 10 Hz) supersedes it. -->
      <NackDelay>10ms</NackDelay>
      <!-- Heartbeats of unacknowledged data: at 10 Hz the next sample reveals a gap anyway
           (and carries a piggybacked heartbeat), so the periodic ones are spaced out; each
           costs an 80 B packet on the link. -->
      <HeartbeatInterval min="200ms" minsched="200ms" max="2s">500ms</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
