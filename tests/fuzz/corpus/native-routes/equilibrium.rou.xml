<routes>
    <!-- A leader at a constant 5 m/s and a follower that wants 20 m/s: the IDM's steady gap. -->
    <vType id="slow" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" maxSpeed="5" speedFactor="1" speedDev="0"/>
    <vType id="fast" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" speedFactor="1" speedDev="0"/>
    <route id="r" edges="long"/>
    <vehicle id="leader" type="slow" route="r" depart="0" departPos="200" departSpeed="5"/>
    <vehicle id="follower" type="fast" route="r" depart="0" departPos="100" departSpeed="5"/>
    <vehicle id="alone" type="fast" route="r" depart="0" departPos="5" departSpeed="0"/>
</routes>
