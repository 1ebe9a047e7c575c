<routes>
    <!-- A platoon at 20 m/s meets a speed-limit drop to 10 m/s at 1000 m. -->
    <vType id="car" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" speedFactor="1" speedDev="0"/>
    <route id="r" edges="fast slow"/>
    <vehicle id="p0" type="car" route="r" depart="0" departPos="400" departSpeed="20"/>
    <vehicle id="p1" type="car" route="r" depart="0" departPos="350" departSpeed="20"/>
    <vehicle id="p2" type="car" route="r" depart="0" departPos="300" departSpeed="20"/>
    <vehicle id="p3" type="car" route="r" depart="0" departPos="250" departSpeed="20"/>
    <vehicle id="p4" type="car" route="r" depart="2" departPos="0" departSpeed="0"/>
</routes>
