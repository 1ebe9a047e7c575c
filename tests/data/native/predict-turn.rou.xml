<routes>
    <!-- Two cars at a constant 6 m/s (their maxSpeed, below every limit): c turns right from WC to
         CS, s goes straight from EC to CW, both on green (indices 9 and 4 are green from 45 to
         87 s; c reaches the stop line at 50 + 92.8 / 6 = 65.5 s, s at 50 + 192.8 / 6 = 82.1 s). -->
    <vType id="car" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" maxSpeed="6" speedFactor="1" speedDev="0"/>
    <route id="r" edges="WC CS"/>
    <route id="s" edges="EC CW"/>
    <vehicle id="c" type="car" route="r" depart="50" departPos="200" departSpeed="6"/>
    <vehicle id="s" type="car" route="s" depart="50" departPos="100" departSpeed="6"/>
</routes>
