<routes>
    <!-- Fast followers catch up with a slow leader on one 3000 m lane (limit 20 m/s). -->
    <vType id="slow" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" maxSpeed="8" speedFactor="1" speedDev="0"/>
    <vType id="fast" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" speedFactor="1" speedDev="0"/>
    <route id="r" edges="long"/>
    <vehicle id="leader" type="slow" route="r" depart="0" departPos="300" departSpeed="8"/>
    <vehicle id="f1" type="fast" route="r" depart="0" departPos="200" departSpeed="18"/>
    <vehicle id="f2" type="fast" route="r" depart="0" departPos="150" departSpeed="18"/>
    <vehicle id="f3" type="fast" route="r" depart="0" departPos="100" departSpeed="15"/>
    <vehicle id="f4" type="fast" route="r" depart="0" departPos="40" departSpeed="10"/>
</routes>
