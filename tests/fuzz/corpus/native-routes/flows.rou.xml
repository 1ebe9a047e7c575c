<routes>
    <vType id="car" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" speedFactor="1" speedDev="0.1"/>
    <route id="fs" edges="fast slow"/>
    <flow id="f" type="car" route="fs" begin="0" end="10" period="2" departSpeed="max" departLane="best" departPos="free"/>
    <flow id="p" type="car" begin="0" end="10" probability="0.3" departSpeed="random" departPos="random">
        <route edges="twolane"/>
    </flow>
    <vehicle id="v" depart="1.5" departLane="1" departSpeed="desired">
        <route edges="twolane"/>
    </vehicle>
</routes>
