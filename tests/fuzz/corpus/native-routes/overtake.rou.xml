<routes>
    <!-- A fast car behind a slow one on a two-lane road (limit 30 m/s). -->
    <vType id="slow" carFollowModel="IDM" length="5" minGap="2.5" maxSpeed="10" speedFactor="1" speedDev="0"/>
    <vType id="fast" carFollowModel="IDM" length="5" minGap="2.5" maxSpeed="25" speedFactor="1" speedDev="0"/>
    <route id="r" edges="twolane"/>
    <vehicle id="slow" type="slow" route="r" depart="0" departPos="300" departSpeed="10" departLane="0"/>
    <vehicle id="fast" type="fast" route="r" depart="0" departPos="50" departSpeed="25" departLane="0"/>
</routes>
