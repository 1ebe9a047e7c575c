<routes>
    <!-- Permissive left turns from the west against the straight flow from the east, and straight
         cars behind the left turners on the same lane. -->
    <vType id="car" carFollowModel="IDM" length="5" minGap="2.5" accel="2.6" decel="4.5" tau="1" speedFactor="1" speedDev="0"/>
    <route id="wn" edges="WC CN"/>
    <route id="we" edges="WC CE"/>
    <route id="ew" edges="EC CW"/>
    <flow id="wn" type="car" route="wn" begin="0" end="600" period="5" departSpeed="max"/>
    <flow id="ew" type="car" route="ew" begin="0" end="600" period="12" departSpeed="max"/>
    <flow id="we" type="car" route="we" begin="2.5" end="600" period="5" departSpeed="max"/>
</routes>
