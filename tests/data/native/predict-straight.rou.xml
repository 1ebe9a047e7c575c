<routes>
    <!-- One car at a constant 10 m/s (its maxSpeed, below both limits) across the junction from
         edge fast to edge slow. -->
    <vType id="car" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" maxSpeed="10" speedFactor="1" speedDev="0"/>
    <route id="r" edges="fast slow"/>
    <vehicle id="c" type="car" route="r" depart="0" departPos="900" departSpeed="10"/>
</routes>
