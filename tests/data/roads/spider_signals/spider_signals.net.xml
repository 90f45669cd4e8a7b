<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T12:34:50.627854+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="5"/>
        <spider.circle-number value="3"/>
        <spider.space-radius value="100"/>
        <spider.omit-center value="true"/>
    </spider_network>

    <output>
        <output-file value="spider_signals.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default.lanewidth value="3.5"/>
        <default.speed value="13.89"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="242.71,285.32" convBoundary="0.00,0.00,542.71,570.63" origBoundary="-242.71,-285.32,300.00,285.32" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="8.55" length="8.46" width="3.50" shape="349.18,290.57 347.33,290.84 345.55,291.65 343.86,292.99 342.26,294.87"/>
        <lane id=":B1_0_1" index="1" speed="9.99" length="11.75" width="3.50" shape="349.18,287.07 346.48,287.43 343.95,288.51 341.60,290.30 339.43,292.81"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="11.25" length="3.32" width="3.50" shape="349.18,287.07 345.89,286.65"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="11.25" length="11.73" width="3.50" shape="345.89,286.65 345.63,286.62 342.35,285.27 339.34,283.03 336.60,279.88"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="8.55" length="8.46" width="3.50" shape="342.26,275.77 343.86,277.65 345.55,278.99 347.33,279.80 349.18,280.07"/>
        <lane id=":B1_3_1" index="1" speed="9.99" length="11.75" width="3.50" shape="339.43,277.83 341.60,280.34 343.95,282.13 346.48,283.21 349.18,283.57"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="9.70" length="16.15" width="3.50" shape="339.43,277.83 341.47,281.57 342.15,285.32 341.47,289.07 339.43,292.81"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="6.71" length="7.28" width="3.50" shape="333.76,288.70 334.69,287.01 334.99,285.32 334.69,283.63 333.76,281.94"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="12.38" length="18.36" width="3.50" shape="333.76,288.70 337.08,284.92 340.75,282.23 344.79,280.61 349.18,280.07"/>
        <lane id=":B1_7_1" index="1" speed="11.25" length="15.05" width="3.50" shape="336.60,290.76 339.34,287.61 342.35,285.37 345.63,284.02 349.18,283.57"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="8.55" length="8.45" width="3.50" shape="270.62,388.20 269.79,386.52 268.47,385.08 266.67,383.89 264.39,382.94"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="12.37" length="18.36" width="3.50" shape="270.62,388.20 269.77,383.85 270.06,379.52 271.49,375.19 274.06,370.87"/>
        <lane id=":B2_1_1" index="1" speed="11.24" length="15.05" width="3.50" shape="273.95,387.12 273.28,383.60 273.54,380.07 274.75,376.51 276.89,372.93"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="8.55" length="8.45" width="3.50" shape="282.55,377.04 281.26,379.15 280.50,381.17 280.29,383.10 280.60,384.95"/>
        <lane id=":B2_3_1" index="1" speed="9.99" length="11.75" width="3.50" shape="279.72,374.98 278.01,377.83 277.02,380.62 276.78,383.35 277.27,386.04"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="9.70" length="3.95" width="3.50" shape="279.72,374.98 277.01,377.85"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.70" length="12.20" width="3.50" shape="277.01,377.85 276.79,378.08 273.44,379.89 269.66,380.40 265.47,379.62"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="6.71" length="7.28" width="3.50" shape="267.63,372.96 269.52,373.31 271.23,373.08 272.74,372.27 274.06,370.87"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="11.24" length="15.05" width="3.50" shape="266.55,376.29 270.39,377.93 273.46,380.10 275.75,382.80 277.27,386.04"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="8.55" length="8.46" width="3.50" shape="167.78,351.56 165.37,350.98 163.22,350.89 161.31,351.28 159.65,352.15"/>
        <lane id=":B3_0_1" index="1" speed="9.99" length="11.76" width="3.50" shape="168.86,348.23 165.62,347.48 162.67,347.41 159.99,348.02 157.59,349.32"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="9.70" length="3.95" width="3.50" shape="168.86,348.23 165.29,346.54"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="9.70" length="12.20" width="3.50" shape="165.29,346.54 165.01,346.40 162.25,343.77 160.60,340.34 160.05,336.11"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="6.71" length="7.28" width="3.50" shape="167.05,336.11 167.30,338.02 168.04,339.56 169.29,340.75 171.02,341.58"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="11.25" length="15.06" width="3.50" shape="163.55,336.11 163.18,340.26 162.06,343.85 160.20,346.87 157.59,349.32"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="8.55" length="8.46" width="3.50" shape="153.48,343.66 154.82,342.35 155.78,340.65 156.36,338.57 156.55,336.11"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="12.38" length="18.36" width="3.50" shape="153.48,343.66 157.35,341.51 161.56,340.45 166.12,340.47 171.02,341.58"/>
        <lane id=":B3_6_1" index="1" speed="11.25" length="15.06" width="3.50" shape="155.53,346.49 158.67,344.77 162.12,343.93 165.87,343.97 169.94,344.90"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="8.55" length="8.46" width="3.50" shape="156.55,234.53 156.36,232.07 155.78,229.99 154.82,228.29 153.48,226.98"/>
        <lane id=":B4_0_1" index="1" speed="9.99" length="11.75" width="3.50" shape="160.05,234.53 159.77,231.22 158.92,228.39 157.51,226.03 155.53,224.15"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="9.70" length="3.95" width="3.50" shape="160.05,234.53 160.56,230.61"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="9.70" length="12.20" width="3.50" shape="160.56,230.61 160.60,230.30 162.25,226.87 165.01,224.24 168.86,222.41"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="6.71" length="7.28" width="3.50" shape="171.02,229.06 169.28,229.89 168.04,231.08 167.30,232.62 167.05,234.53"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="11.25" length="15.05" width="3.50" shape="169.94,225.73 165.87,226.67 162.12,226.71 158.67,225.87 155.53,224.15"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="8.55" length="8.46" width="3.50" shape="159.65,218.49 161.31,219.36 163.22,219.75 165.37,219.66 167.78,219.08"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="12.37" length="18.36" width="3.50" shape="159.65,218.49 162.89,221.51 165.20,225.19 166.59,229.53 167.05,234.53"/>
        <lane id=":B4_6_1" index="1" speed="11.25" length="15.05" width="3.50" shape="157.59,221.32 160.20,223.77 162.06,226.79 163.18,230.37 163.55,234.53"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="6.71" length="7.28" width="3.50" shape="274.06,199.76 272.74,198.36 271.23,197.55 269.52,197.32 267.63,197.67"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="12.37" length="18.36" width="3.50" shape="274.06,199.76 271.49,195.44 270.06,191.11 269.77,186.78 270.62,182.43"/>
        <lane id=":B5_1_1" index="1" speed="11.25" length="15.05" width="3.50" shape="276.89,197.70 274.75,194.12 273.54,190.56 273.28,187.03 273.95,183.51"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="8.55" length="8.46" width="3.50" shape="280.60,185.68 280.29,187.53 280.50,189.46 281.26,191.48 282.55,193.59"/>
        <lane id=":B5_3_1" index="1" speed="9.99" length="11.75" width="3.50" shape="277.27,184.59 276.78,187.28 277.02,190.01 278.01,192.80 279.72,195.65"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="11.25" length="3.32" width="3.50" shape="277.27,184.59 275.86,187.60"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="11.25" length="11.73" width="3.50" shape="275.86,187.60 275.75,187.83 273.46,190.53 270.39,192.71 266.55,194.34"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="8.55" length="8.46" width="3.50" shape="264.39,187.69 266.67,186.74 268.47,185.55 269.79,184.11 270.62,182.43"/>
        <lane id=":B5_6_1" index="1" speed="9.99" length="11.75" width="3.50" shape="265.47,191.02 268.53,189.72 270.96,188.04 272.77,185.97 273.95,183.51"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="9.70" length="16.15" width="3.50" shape="265.47,191.02 269.66,190.23 273.44,190.74 276.79,192.55 279.72,195.65"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="12.52" length="18.80" width="3.50" shape="450.28,290.57 447.58,291.33 444.39,293.62 440.71,297.42 436.53,302.76"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="25.31" width="3.50" shape="450.28,290.57 424.97,290.57"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="25.31" width="3.50" shape="450.28,287.07 424.97,287.07"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="4.14" width="3.50" shape="450.28,287.07 446.23,286.20"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="13.89" length="21.17" width="3.50" shape="446.23,286.20 445.89,286.13 441.20,283.30 436.19,278.59 430.87,272.00"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="12.52" length="18.80" width="3.50" shape="436.53,267.88 440.71,273.22 444.39,277.02 447.58,279.31 450.28,280.07"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.71" length="33.15" width="3.50" shape="433.70,269.94 437.89,277.63 439.29,285.32 437.89,293.01 433.70,300.70"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="8.69" length="8.38" width="3.50" shape="433.70,269.94 436.49,276.26 436.28,277.72"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="8.69" length="16.52" width="3.50" shape="436.28,277.72 435.69,281.75 431.72,285.61 424.97,287.07"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="5.70" length="9.77" width="3.50" shape="424.97,280.07 427.95,279.69 429.45,278.57 429.48,276.69 428.04,274.06"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="13.89" length="25.31" width="3.50" shape="424.97,280.07 450.28,280.07"/>
        <lane id=":C1_8_1" index="1" speed="13.89" length="25.31" width="3.50" shape="424.97,283.57 450.28,283.57"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="8.69" length="4.11" width="3.50" shape="424.97,283.57 428.99,284.44"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="8.69" length="20.78" width="3.50" shape="428.99,284.44 431.72,285.03 435.69,288.89 436.49,294.38 433.70,300.70"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="5.70" length="9.77" width="3.50" shape="428.04,296.58 429.48,293.95 429.45,292.07 427.95,290.95 424.97,290.57"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="12.32" length="26.57" width="3.50" shape="428.04,296.58 432.09,289.71 433.92,283.32 433.51,277.41 430.87,272.00"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="4.67" width="3.50" shape="430.87,298.64 433.80,295.01"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="13.89" length="20.65" width="3.50" shape="433.80,295.01 436.19,292.05 441.20,287.34 445.89,284.51 450.28,283.57"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="12.52" length="18.80" width="3.50" shape="301.86,484.35 300.30,482.02 297.14,479.70 292.38,477.37 286.02,475.04"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="25.31" width="3.50" shape="301.86,484.35 294.04,460.28"/>
        <lane id=":C2_1_1" index="1" speed="13.89" length="25.31" width="3.50" shape="305.18,483.27 297.36,459.20"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="13.89" length="4.14" width="3.50" shape="305.18,483.27 304.76,479.15"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="13.89" length="21.17" width="3.50" shape="304.76,479.15 304.72,478.81 305.96,473.47 308.89,467.25 313.52,460.15"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="12.52" length="18.80" width="3.50" shape="319.18,464.27 315.40,469.89 312.92,474.57 311.73,478.31 311.84,481.10"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="13.71" length="33.15" width="3.50" shape="316.35,462.21 310.33,468.57 303.45,472.27 295.71,473.32 287.10,471.71"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="8.69" length="8.38" width="3.50" shape="316.35,462.21 311.20,466.81 309.75,467.06"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="8.69" length="16.52" width="3.50" shape="309.75,467.06 305.74,467.75 300.84,465.17 297.36,459.20"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="5.70" length="9.77" width="3.50" shape="304.02,457.04 305.30,459.75 306.84,460.84 308.63,460.28 310.69,458.09"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="13.89" length="25.31" width="3.50" shape="304.02,457.04 311.84,481.10"/>
        <lane id=":C2_8_1" index="1" speed="13.89" length="25.31" width="3.50" shape="300.69,458.12 308.51,482.19"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="8.69" length="4.11" width="3.50" shape="300.69,458.12 301.11,462.21"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="8.69" length="20.78" width="3.50" shape="301.11,462.21 301.39,464.99 298.94,469.96 293.97,472.41 287.10,471.71"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="5.70" length="9.77" width="3.50" shape="289.26,465.06 292.21,465.62 293.99,465.01 294.60,463.23 294.04,460.28"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="12.32" length="26.57" width="3.50" shape="289.26,465.06 297.06,466.79 303.70,466.55 309.19,464.34 313.52,460.15"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="13.89" length="4.67" width="3.50" shape="288.18,468.38 292.54,470.05"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="13.89" length="20.64" width="3.50" shape="292.54,470.05 296.10,471.41 302.12,474.71 306.26,478.31 308.51,482.19"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="12.52" length="18.80" width="3.50" shape="96.15,413.34 89.63,411.49 84.41,410.57 80.49,410.60 77.86,411.57"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="13.71" length="33.14" width="3.50" shape="97.23,410.02 89.32,406.26 83.67,400.86 80.28,393.82 79.15,385.13"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="8.69" length="8.38" width="3.50" shape="97.23,410.02 91.26,406.54 90.57,405.24"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="8.69" length="16.52" width="3.50" shape="90.57,405.24 88.68,401.64 89.62,396.18 94.22,391.03"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="98.34,396.69 96.15,398.75 95.59,400.54 96.68,402.08 99.39,403.36"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="25.31" width="3.50" shape="98.34,396.69 77.86,411.57"/>
        <lane id=":C3_4_1" index="1" speed="13.89" length="25.31" width="3.50" shape="96.28,393.86 75.81,408.73"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="8.69" length="4.11" width="3.50" shape="96.28,393.86 92.51,395.52"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="8.69" length="20.78" width="3.50" shape="92.51,395.52 89.96,396.65 84.47,395.86 80.61,391.89 79.15,385.13"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="5.70" length="9.77" width="3.50" shape="86.15,385.13 86.53,388.11 87.65,389.62 89.53,389.64 92.17,388.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="12.32" length="26.57" width="3.50" shape="86.15,385.13 86.91,393.08 89.19,399.32 92.99,403.86 98.31,406.69"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="13.89" length="4.67" width="3.50" shape="82.65,385.13 82.41,389.79"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="13.89" length="20.64" width="3.50" shape="82.41,389.79 82.22,393.59 80.94,400.35 78.80,405.39 75.81,408.73"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="12.52" length="18.79" width="3.50" shape="71.69,403.07 73.42,400.87 74.66,397.15 75.40,391.90 75.65,385.13"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="13.89" length="25.31" width="3.50" shape="71.69,403.07 92.17,388.20"/>
        <lane id=":C3_11_1" index="1" speed="13.89" length="25.31" width="3.50" shape="73.75,405.90 94.22,391.03"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="13.89" length="4.14" width="3.50" shape="73.75,405.90 77.54,404.22"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="13.89" length="21.17" width="3.50" shape="77.54,404.22 77.85,404.09 83.31,403.61 90.13,404.48 98.31,406.69"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="12.52" length="18.80" width="3.50" shape="75.65,185.50 75.40,178.73 74.66,173.48 73.42,169.76 71.69,167.56"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="13.71" length="33.15" width="3.50" shape="79.15,185.50 80.28,176.81 83.67,169.77 89.32,164.37 97.23,160.61"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="8.69" length="8.38" width="3.50" shape="79.15,185.50 80.61,178.75 81.64,177.69"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="8.69" length="16.52" width="3.50" shape="81.64,177.69 84.47,174.78 89.96,173.98 96.28,176.77"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="92.16,182.43 89.53,180.99 87.65,181.02 86.53,182.52 86.15,185.50"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="25.31" width="3.50" shape="92.16,182.43 71.69,167.56"/>
        <lane id=":C4_4_1" index="1" speed="13.89" length="25.31" width="3.50" shape="94.22,179.60 73.75,164.73"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="8.69" length="4.11" width="3.50" shape="94.22,179.60 91.48,176.53"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="8.69" length="20.78" width="3.50" shape="91.48,176.53 89.62,174.45 88.68,168.99 91.26,164.09 97.23,160.61"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="5.70" length="9.77" width="3.50" shape="99.39,167.27 96.67,168.55 95.59,170.09 96.15,171.88 98.34,173.94"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="12.32" length="26.57" width="3.50" shape="99.39,167.27 92.07,170.45 86.84,174.55 83.70,179.56 82.65,185.50"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="13.89" length="4.67" width="3.50" shape="98.31,163.94 93.80,165.16"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="13.89" length="20.64" width="3.50" shape="93.80,165.16 90.13,166.15 83.31,167.02 77.85,166.54 73.75,164.73"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="12.52" length="18.79" width="3.50" shape="77.86,159.07 80.49,160.03 84.41,160.06 89.63,159.14 96.15,157.29"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="13.89" length="25.31" width="3.50" shape="77.86,159.07 98.34,173.94"/>
        <lane id=":C4_11_1" index="1" speed="13.89" length="25.31" width="3.50" shape="75.81,161.90 96.28,176.77"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="13.89" length="4.14" width="3.50" shape="75.81,161.90 78.57,164.98"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="13.89" length="21.17" width="3.50" shape="78.57,164.98 78.80,165.24 80.94,170.28 82.22,177.04 82.65,185.50"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.70" length="9.77" width="3.50" shape="310.69,112.55 308.63,110.36 306.84,109.80 305.30,110.88 304.02,113.60"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="12.32" length="26.57" width="3.50" shape="310.69,112.55 305.40,106.56 299.89,102.85 294.15,101.42 288.18,102.26"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="13.89" length="4.67" width="3.50" shape="313.52,110.49 310.97,106.58"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="13.89" length="20.64" width="3.50" shape="310.97,106.58 308.89,103.39 305.96,97.17 304.72,91.83 305.18,87.37"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="12.52" length="18.80" width="3.50" shape="311.84,89.54 311.73,92.33 312.92,96.07 315.40,100.75 319.18,106.37"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="25.31" width="3.50" shape="311.84,89.54 304.02,113.60"/>
        <lane id=":C5_4_1" index="1" speed="13.89" length="25.31" width="3.50" shape="308.51,88.45 300.69,112.52"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="13.89" length="4.14" width="3.50" shape="308.51,88.45 306.43,92.04"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="13.89" length="21.17" width="3.50" shape="306.43,92.04 306.26,92.33 302.12,95.93 296.10,99.23 288.18,102.26"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="12.52" length="18.79" width="3.50" shape="286.02,95.60 292.38,93.27 297.14,90.94 300.30,88.62 301.85,86.29"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="13.71" length="33.14" width="3.50" shape="287.10,98.93 295.71,97.32 303.45,98.37 310.33,102.07 316.35,108.43"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="8.69" length="8.38" width="3.50" shape="287.10,98.93 293.97,98.23 295.29,98.88"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="8.69" length="16.52" width="3.50" shape="295.29,98.88 298.94,100.68 301.39,105.65 300.69,112.52"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="5.70" length="9.77" width="3.50" shape="294.04,110.36 294.60,107.41 293.99,105.63 292.21,105.02 289.26,105.58"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="13.89" length="25.30" width="3.50" shape="294.04,110.36 301.85,86.29"/>
        <lane id=":C5_11_1" index="1" speed="13.89" length="25.30" width="3.50" shape="297.36,111.44 305.18,87.37"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="8.69" length="4.11" width="3.50" shape="297.36,111.44 299.43,107.88"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="8.69" length="20.78" width="3.50" shape="299.43,107.88 300.84,105.47 305.74,102.89 311.20,103.83 316.35,108.43"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="13.89" length="37.58" width="3.50" shape="536.53,267.88 541.28,276.60 542.87,285.32 541.28,294.04 536.53,302.76"/>
        <lane id=":D1_0_1" index="1" speed="13.71" length="33.15" width="3.50" shape="533.70,269.94 537.89,277.63 539.29,285.32 537.89,293.01 533.70,300.70"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="8.69" length="7.10" width="3.50" shape="533.70,269.94 536.49,276.26 536.46,276.45"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="8.69" length="17.80" width="3.50" shape="536.46,276.45 535.69,281.75 531.72,285.61 524.97,287.07"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="524.97,280.07 527.95,279.69 529.45,278.57 529.48,276.69 528.04,274.06"/>
        <lane id=":D1_3_1" index="1" speed="7.63" length="18.79" width="3.50" shape="524.97,283.57 530.70,282.85 533.60,280.68 533.65,277.06 530.87,272.00"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="8.69" length="24.90" width="3.50" shape="524.97,283.57 531.72,285.03 535.69,288.89 536.49,294.38 533.70,300.70"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="5.70" length="9.77" width="3.50" shape="528.04,296.58 529.48,293.95 529.45,292.07 527.95,290.95 524.97,290.57"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="11.79" length="24.28" width="3.50" shape="528.04,296.58 531.11,290.95 532.13,285.32 531.11,279.69 528.04,274.06"/>
        <lane id=":D1_7_1" index="1" speed="12.79" length="28.71" width="3.50" shape="530.87,298.64 534.50,291.98 535.71,285.32 534.50,278.66 530.87,272.00"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="13.89" length="37.58" width="3.50" shape="350.08,559.37 343.26,566.58 335.46,570.78 326.68,571.97 316.92,570.14"/>
        <lane id=":D2_0_1" index="1" speed="13.71" length="33.14" width="3.50" shape="347.25,557.31 341.23,563.67 334.35,567.37 326.61,568.42 318.00,566.81"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="8.69" length="7.10" width="3.50" shape="347.25,557.31 342.10,561.91 341.91,561.94"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="8.69" length="17.80" width="3.50" shape="341.91,561.94 336.64,562.85 331.74,560.27 328.26,554.30"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="334.92,552.14 336.20,554.86 337.74,555.94 339.53,555.38 341.59,553.19"/>
        <lane id=":D2_3_1" index="1" speed="7.63" length="18.79" width="3.50" shape="331.59,553.22 334.05,558.45 337.01,560.53 340.47,559.46 344.42,555.25"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="8.69" length="24.90" width="3.50" shape="331.59,553.22 332.29,560.09 329.84,565.06 324.87,567.51 318.00,566.81"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="5.70" length="9.77" width="3.50" shape="320.16,560.16 323.11,560.72 324.89,560.11 325.50,558.33 324.94,555.38"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="11.79" length="24.28" width="3.50" shape="320.16,560.16 326.47,561.33 332.14,560.57 337.18,557.85 341.59,553.19"/>
        <lane id=":D2_7_1" index="1" speed="12.79" length="28.71" width="3.50" shape="319.08,563.48 326.54,564.88 333.25,563.97 339.21,560.76 344.42,555.25"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="13.89" length="37.58" width="3.50" shape="15.25,472.12 6.28,467.86 -0.13,461.74 -3.97,453.76 -5.25,443.91"/>
        <lane id=":D3_0_1" index="1" speed="13.71" length="33.15" width="3.50" shape="16.33,468.80 8.42,465.04 2.77,459.64 -0.62,452.60 -1.75,443.91"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="8.69" length="7.10" width="3.50" shape="16.33,468.80 10.36,465.32 10.27,465.15"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="8.69" length="17.80" width="3.50" shape="10.27,465.15 7.78,460.42 8.72,454.96 13.32,449.81"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="17.44,455.47 15.25,457.53 14.69,459.32 15.77,460.86 18.49,462.14"/>
        <lane id=":D3_3_1" index="1" speed="7.63" length="18.79" width="3.50" shape="15.38,452.64 11.17,456.59 10.10,460.05 12.18,463.01 17.41,465.47"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="8.69" length="24.90" width="3.50" shape="15.38,452.64 9.06,455.43 3.57,454.63 -0.29,450.66 -1.75,443.91"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="5.70" length="9.77" width="3.50" shape="5.25,443.91 5.63,446.89 6.75,448.39 8.63,448.42 11.26,446.98"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="11.79" length="24.28" width="3.50" shape="5.25,443.91 6.08,450.27 8.56,455.43 12.70,459.39 18.49,462.14"/>
        <lane id=":D3_7_1" index="1" speed="12.79" length="28.71" width="3.50" shape="1.75,443.91 2.73,451.43 5.67,457.53 10.56,462.21 17.41,465.47"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="13.89" length="37.58" width="3.50" shape="-5.25,126.72 -3.97,116.87 -0.13,108.89 6.28,102.77 15.25,98.51"/>
        <lane id=":D4_0_1" index="1" speed="13.71" length="33.15" width="3.50" shape="-1.75,126.72 -0.62,118.03 2.77,110.99 8.42,105.59 16.33,101.83"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="8.69" length="7.10" width="3.50" shape="-1.75,126.72 -0.29,119.97 -0.16,119.83"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="8.69" length="17.80" width="3.50" shape="-0.16,119.83 3.57,116.00 9.06,115.20 15.38,117.99"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="5.70" length="9.77" width="3.50" shape="11.26,123.65 8.63,122.21 6.75,122.24 5.63,123.74 5.25,126.72"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="8.69" length="24.90" width="3.50" shape="13.32,120.82 8.72,115.67 7.78,110.21 10.36,105.31 16.33,101.83"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="5.70" length="9.77" width="3.50" shape="18.49,108.49 15.77,109.77 14.69,111.31 15.25,113.10 17.44,115.16"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="11.79" length="24.28" width="3.50" shape="18.49,108.49 12.70,111.24 8.56,115.20 6.08,120.36 5.25,126.72"/>
        <lane id=":D4_6_1" index="1" speed="12.79" length="28.71" width="3.50" shape="17.41,105.16 10.56,108.42 5.67,113.10 2.73,119.20 1.75,126.72"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.70" length="9.77" width="3.50" shape="341.59,17.44 339.53,15.25 337.74,14.69 336.20,15.78 334.92,18.49"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="11.79" length="24.28" width="3.50" shape="341.59,17.44 337.18,12.78 332.14,10.06 326.47,9.30 320.16,10.47"/>
        <lane id=":D5_1_1" index="1" speed="12.79" length="28.71" width="3.50" shape="344.42,15.38 339.21,9.87 333.25,6.66 326.54,5.75 319.08,7.15"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="13.89" length="37.58" width="3.50" shape="316.92,0.49 326.68,-1.34 335.46,-0.15 343.26,4.05 350.08,11.26"/>
        <lane id=":D5_3_1" index="1" speed="13.71" length="33.14" width="3.50" shape="318.00,3.82 326.61,2.21 334.35,3.26 341.23,6.96 347.25,13.32"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="8.69" length="7.10" width="3.50" shape="318.00,3.82 324.87,3.12 325.04,3.20"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="8.69" length="17.80" width="3.50" shape="325.04,3.20 329.84,5.57 332.29,10.54 331.59,17.41"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="5.70" length="9.77" width="3.50" shape="324.94,15.25 325.50,12.30 324.89,10.52 323.11,9.91 320.16,10.47"/>
        <lane id=":D5_6_1" index="1" speed="7.63" length="18.79" width="3.50" shape="328.26,16.33 329.35,10.65 328.18,7.23 324.76,6.06 319.08,7.15"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="8.69" length="24.90" width="3.50" shape="328.26,16.33 331.74,10.36 336.64,7.78 342.10,8.72 347.25,13.32"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="101.57" width="3.50" shape="342.26,294.87 282.55,377.04"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="101.57" width="3.50" shape="339.43,292.81 279.72,374.98"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="13.89" length="101.58" width="3.50" shape="333.76,281.94 274.06,199.76"/>
        <lane id="B1B5_1" index="1" speed="13.89" length="101.58" width="3.50" shape="336.60,279.88 276.89,197.70"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="75.79" width="3.50" shape="349.18,280.07 424.97,280.07"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="75.79" width="3.50" shape="349.18,283.57 424.97,283.57"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="101.57" width="3.50" shape="274.06,370.87 333.76,288.70"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="101.57" width="3.50" shape="276.89,372.93 336.60,290.76"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="101.58" width="3.50" shape="264.39,382.94 167.78,351.56"/>
        <lane id="B2B3_1" index="1" speed="13.89" length="101.58" width="3.50" shape="265.47,379.62 168.86,348.23"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="75.79" width="3.50" shape="280.60,384.95 304.02,457.04"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="75.79" width="3.50" shape="277.27,386.04 300.69,458.12"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="101.58" width="3.50" shape="171.02,341.58 267.63,372.96"/>
        <lane id="B3B2_1" index="1" speed="13.89" length="101.58" width="3.50" shape="169.94,344.90 266.55,376.29"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="101.58" width="3.50" shape="156.55,336.11 156.55,234.53"/>
        <lane id="B3B4_1" index="1" speed="13.89" length="101.58" width="3.50" shape="160.05,336.11 160.05,234.53"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="75.78" width="3.50" shape="159.65,352.15 98.34,396.69"/>
        <lane id="B3C3_1" index="1" speed="13.89" length="75.78" width="3.50" shape="157.59,349.32 96.28,393.86"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="101.58" width="3.50" shape="167.05,234.53 167.05,336.11"/>
        <lane id="B4B3_1" index="1" speed="13.89" length="101.58" width="3.50" shape="163.55,234.53 163.55,336.11"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="101.58" width="3.50" shape="167.78,219.08 264.39,187.69"/>
        <lane id="B4B5_1" index="1" speed="13.89" length="101.58" width="3.50" shape="168.86,222.41 265.47,191.02"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="75.79" width="3.50" shape="153.48,226.98 92.16,182.43"/>
        <lane id="B4C4_1" index="1" speed="13.89" length="75.79" width="3.50" shape="155.53,224.15 94.22,179.60"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="13.89" length="101.58" width="3.50" shape="282.55,193.59 342.26,275.77"/>
        <lane id="B5B1_1" index="1" speed="13.89" length="101.58" width="3.50" shape="279.72,195.65 339.43,277.83"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="101.58" width="3.50" shape="267.63,197.67 171.02,229.06"/>
        <lane id="B5B4_1" index="1" speed="13.89" length="101.58" width="3.50" shape="266.55,194.34 169.94,225.73"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="75.78" width="3.50" shape="270.62,182.43 294.04,110.36"/>
        <lane id="B5C5_1" index="1" speed="13.89" length="75.78" width="3.50" shape="273.95,183.51 297.36,111.44"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="75.79" width="3.50" shape="424.97,290.57 349.18,290.57"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="75.79" width="3.50" shape="424.97,287.07 349.18,287.07"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="199.64" width="3.50" shape="436.53,302.76 319.18,464.27"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="199.64" width="3.50" shape="433.70,300.70 316.35,462.21"/>
    </edge>
    <edge id="C1C5" from="C1" to="C5" priority="-1">
        <lane id="C1C5_0" index="0" speed="13.89" length="199.64" width="3.50" shape="428.04,274.06 310.69,112.55"/>
        <lane id="C1C5_1" index="1" speed="13.89" length="199.64" width="3.50" shape="430.87,272.00 313.52,110.49"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="74.69" width="3.50" shape="450.28,280.07 524.97,280.07"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="74.69" width="3.50" shape="450.28,283.57 524.97,283.57"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="75.79" width="3.50" shape="294.04,460.28 270.62,388.20"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="75.79" width="3.50" shape="297.36,459.20 273.95,387.12"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="199.64" width="3.50" shape="310.69,458.09 428.04,296.58"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="199.64" width="3.50" shape="313.52,460.15 430.87,298.64"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="199.64" width="3.50" shape="286.02,475.04 96.15,413.34"/>
        <lane id="C2C3_1" index="1" speed="13.89" length="199.64" width="3.50" shape="287.10,471.71 97.23,410.02"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="74.69" width="3.50" shape="311.84,481.10 334.92,552.14"/>
        <lane id="C2D2_1" index="1" speed="13.89" length="74.69" width="3.50" shape="308.51,482.19 331.59,553.22"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="75.78" width="3.50" shape="92.17,388.20 153.48,343.66"/>
        <lane id="C3B3_1" index="1" speed="13.89" length="75.78" width="3.50" shape="94.22,391.03 155.53,346.49"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="199.64" width="3.50" shape="99.39,403.36 289.26,465.06"/>
        <lane id="C3C2_1" index="1" speed="13.89" length="199.64" width="3.50" shape="98.31,406.69 288.18,468.38"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="199.63" width="3.50" shape="75.65,385.13 75.65,185.50"/>
        <lane id="C3C4_1" index="1" speed="13.89" length="199.63" width="3.50" shape="79.15,385.13 79.15,185.50"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="74.69" width="3.50" shape="77.86,411.57 17.44,455.47"/>
        <lane id="C3D3_1" index="1" speed="13.89" length="74.69" width="3.50" shape="75.81,408.73 15.38,452.64"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="75.79" width="3.50" shape="98.34,173.94 159.65,218.49"/>
        <lane id="C4B4_1" index="1" speed="13.89" length="75.79" width="3.50" shape="96.28,176.77 157.59,221.32"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="199.63" width="3.50" shape="86.15,185.50 86.15,385.13"/>
        <lane id="C4C3_1" index="1" speed="13.89" length="199.63" width="3.50" shape="82.65,185.50 82.65,385.13"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="199.64" width="3.50" shape="96.15,157.29 286.02,95.60"/>
        <lane id="C4C5_1" index="1" speed="13.89" length="199.64" width="3.50" shape="97.23,160.61 287.10,98.93"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="74.69" width="3.50" shape="71.69,167.56 11.26,123.65"/>
        <lane id="C4D4_1" index="1" speed="13.89" length="74.69" width="3.50" shape="73.75,164.73 13.32,120.82"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="75.78" width="3.50" shape="304.02,113.60 280.60,185.68"/>
        <lane id="C5B5_1" index="1" speed="13.89" length="75.78" width="3.50" shape="300.69,112.52 277.27,184.59"/>
    </edge>
    <edge id="C5C1" from="C5" to="C1" priority="-1">
        <lane id="C5C1_0" index="0" speed="13.89" length="199.64" width="3.50" shape="319.18,106.37 436.53,267.88"/>
        <lane id="C5C1_1" index="1" speed="13.89" length="199.64" width="3.50" shape="316.35,108.43 433.70,269.94"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="199.64" width="3.50" shape="289.26,105.58 99.39,167.27"/>
        <lane id="C5C4_1" index="1" speed="13.89" length="199.64" width="3.50" shape="288.18,102.26 98.31,163.94"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="74.70" width="3.50" shape="301.85,86.29 324.94,15.25"/>
        <lane id="C5D5_1" index="1" speed="13.89" length="74.70" width="3.50" shape="305.18,87.37 328.26,16.33"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="74.69" width="3.50" shape="524.97,290.57 450.28,290.57"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="74.69" width="3.50" shape="524.97,287.07 450.28,287.07"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="317.19" width="3.50" shape="536.53,302.76 350.08,559.37"/>
        <lane id="D1D2_1" index="1" speed="13.89" length="317.19" width="3.50" shape="533.70,300.70 347.25,557.31"/>
    </edge>
    <edge id="D1D5" from="D1" to="D5" priority="-1">
        <lane id="D1D5_0" index="0" speed="13.89" length="317.20" width="3.50" shape="528.04,274.06 341.59,17.44"/>
        <lane id="D1D5_1" index="1" speed="13.89" length="317.20" width="3.50" shape="530.87,272.00 344.42,15.38"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="74.69" width="3.50" shape="324.94,555.38 301.86,484.35"/>
        <lane id="D2C2_1" index="1" speed="13.89" length="74.69" width="3.50" shape="328.26,554.30 305.18,483.27"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="317.19" width="3.50" shape="341.59,553.19 528.04,296.58"/>
        <lane id="D2D1_1" index="1" speed="13.89" length="317.19" width="3.50" shape="344.42,555.25 530.87,298.64"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="317.19" width="3.50" shape="316.92,570.14 15.25,472.12"/>
        <lane id="D2D3_1" index="1" speed="13.89" length="317.19" width="3.50" shape="318.00,566.81 16.33,468.80"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="74.69" width="3.50" shape="11.26,446.98 71.69,403.07"/>
        <lane id="D3C3_1" index="1" speed="13.89" length="74.69" width="3.50" shape="13.32,449.81 73.75,405.90"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="317.19" width="3.50" shape="18.49,462.14 320.16,560.16"/>
        <lane id="D3D2_1" index="1" speed="13.89" length="317.19" width="3.50" shape="17.41,465.47 319.08,563.48"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="317.19" width="3.50" shape="-5.25,443.91 -5.25,126.72"/>
        <lane id="D3D4_1" index="1" speed="13.89" length="317.19" width="3.50" shape="-1.75,443.91 -1.75,126.72"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="74.69" width="3.50" shape="17.44,115.16 77.86,159.07"/>
        <lane id="D4C4_1" index="1" speed="13.89" length="74.69" width="3.50" shape="15.38,117.99 75.81,161.90"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="317.19" width="3.50" shape="5.25,126.72 5.25,443.91"/>
        <lane id="D4D3_1" index="1" speed="13.89" length="317.19" width="3.50" shape="1.75,126.72 1.75,443.91"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="317.19" width="3.50" shape="15.25,98.51 316.92,0.49"/>
        <lane id="D4D5_1" index="1" speed="13.89" length="317.19" width="3.50" shape="16.33,101.83 318.00,3.82"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="74.70" width="3.50" shape="334.92,18.49 311.84,89.54"/>
        <lane id="D5C5_1" index="1" speed="13.89" length="74.70" width="3.50" shape="331.59,17.41 308.51,88.45"/>
    </edge>
    <edge id="D5D1" from="D5" to="D1" priority="-1">
        <lane id="D5D1_0" index="0" speed="13.89" length="317.20" width="3.50" shape="350.08,11.26 536.53,267.88"/>
        <lane id="D5D1_1" index="1" speed="13.89" length="317.20" width="3.50" shape="347.25,13.32 533.70,269.94"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="317.19" width="3.50" shape="320.16,10.47 18.49,108.49"/>
        <lane id="D5D4_1" index="1" speed="13.89" length="317.19" width="3.50" shape="319.08,7.15 17.41,105.16"/>
    </edge>

    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrr"/>
        <phase duration="3"  state="Gyyyyyrr"/>
        <phase duration="42" state="GrrrrrGG"/>
        <phase duration="3"  state="Grrrrryy"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="B5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="38" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="37" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryygrrrryyg"/>
        <phase duration="6"  state="rrrrrrGrrrrrrG"/>
        <phase duration="3"  state="rrrrrryrrrrrry"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="C5" type="static" programID="0" offset="0">
        <phase duration="38" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yygrrrryygrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrrGGG"/>
        <phase duration="3"  state="yyyrrrGyy"/>
        <phase duration="42" state="rrrGGGGrr"/>
        <phase duration="3"  state="rrryyyGrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="42" state="GGgrrGGG"/>
        <phase duration="3"  state="yyyrrGyy"/>
        <phase duration="42" state="rrrGGGrr"/>
        <phase duration="3"  state="rrryyGrr"/>
    </tlLogic>
    <tlLogic id="D5" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGGGgrrr"/>
        <phase duration="3"  state="Gyyyyyrrr"/>
        <phase duration="42" state="GrrrrrGGG"/>
        <phase duration="3"  state="Grrrrryyy"/>
    </tlLogic>

    <junction id="B1" type="traffic_light" x="342.71" y="285.32" incLanes="C1B1_0 C1B1_1 B5B1_0 B5B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_0_1 :B1_9_0 :B1_3_0 :B1_3_1 :B1_5_0 :B1_6_0 :B1_7_0 :B1_7_1" shape="349.18,292.32 349.18,278.32 347.28,277.92 346.35,277.42 345.44,276.73 344.55,275.83 343.68,274.74 332.35,282.97 333.11,284.54 333.20,285.32 333.11,286.10 332.82,286.89 332.35,287.67 343.67,295.90 345.44,293.91 346.35,293.22 347.28,292.72 348.22,292.42">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="B2" type="traffic_light" x="273.61" y="380.42" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_1_1 :B2_3_0 :B2_3_1 :B2_8_0 :B2_6_0 :B2_7_0" shape="268.95,388.74 282.27,384.41 282.06,382.48 282.24,381.45 282.63,380.37 283.20,379.24 283.97,378.07 272.64,369.84 271.39,371.05 270.67,371.38 269.90,371.53 269.06,371.50 268.17,371.29 263.85,384.61 266.28,385.68 267.23,386.32 267.99,387.05 268.56,387.86">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="B3" type="traffic_light" x="161.80" y="344.10" incLanes="B2B3_0 B2B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_0_1 :B3_8_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_6_1" shape="167.24,353.23 171.56,339.91 170.03,339.09 169.49,338.51 169.11,337.82 168.88,337.02 168.80,336.11 154.80,336.11 154.54,338.76 154.21,339.85 153.75,340.80 153.17,341.60 152.45,342.24 160.68,353.57 162.45,352.77 163.49,352.63 164.64,352.66 165.89,352.86">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B4" type="traffic_light" x="161.80" y="226.54" incLanes="B3B4_0 B3B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_0_1 :B4_8_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_6_1" shape="154.80,234.53 168.80,234.53 169.11,232.82 169.49,232.13 170.03,231.55 170.72,231.08 171.56,230.73 167.24,217.41 164.64,217.98 163.49,218.01 162.45,217.87 161.51,217.56 160.68,217.07 152.45,228.40 153.75,229.84 154.21,230.79 154.54,231.88 154.73,233.13">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="B5" type="traffic_light" x="273.61" y="190.21" incLanes="B1B5_0 B1B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_1_0 :B5_1_1 :B5_3_0 :B5_3_1 :B5_9_0 :B5_6_0 :B5_6_1 :B5_8_0" shape="272.64,200.79 283.97,192.56 282.63,190.27 282.24,189.19 282.06,188.15 282.07,187.16 282.27,186.22 268.95,181.89 267.99,183.58 267.23,184.31 266.28,184.96 265.16,185.53 263.85,186.02 268.17,199.34 269.90,199.10 270.67,199.25 271.39,199.58 272.05,200.10">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="442.71" y="285.32" incLanes="D1C1_0 D1C1_1 C5C1_0 C5C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_14_0 :C1_4_0 :C1_5_0 :C1_15_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_16_0 :C1_11_0 :C1_12_0 :C1_17_0" shape="450.28,292.32 450.28,278.32 447.13,277.05 445.19,275.45 443.02,273.22 440.60,270.36 437.95,266.85 426.62,275.08 427.48,276.88 427.38,277.51 426.93,277.96 426.13,278.23 424.97,278.32 424.97,292.32 426.93,292.68 427.38,293.13 427.48,293.76 427.23,294.57 426.62,295.56 437.95,303.79 440.60,300.28 443.02,297.42 445.19,295.19 447.13,293.59 448.82,292.64">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C2" type="traffic_light" x="304.51" y="475.53" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_14_0 :C2_4_0 :C2_5_0 :C2_15_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_16_0 :C2_11_0 :C2_12_0 :C2_17_0" shape="300.19,484.89 313.51,480.56 313.74,477.18 314.66,474.84 316.11,472.09 318.09,468.90 320.60,465.29 309.27,457.06 307.83,458.44 307.20,458.54 306.63,458.25 306.13,457.57 305.69,456.50 292.37,460.82 292.64,462.80 292.35,463.37 291.78,463.65 290.93,463.66 289.80,463.39 285.48,476.71 289.63,478.15 293.10,479.56 295.89,480.94 298.01,482.29 299.44,483.61">
        <request index="0"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001101000000" foes="11001101100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001110" foes="10011100001110" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000110" foes="11000001100110" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011100001110" foes="00011101001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="C3" type="traffic_light" x="80.90" y="402.87" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_14_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_15_0 :C3_7_0 :C3_8_0 :C3_16_0 :C3_10_0 :C3_11_0 :C3_11_1 :C3_17_0" shape="95.61,415.01 99.93,401.69 98.18,400.75 97.89,400.18 97.99,399.55 98.48,398.86 99.37,398.11 91.14,386.78 89.34,387.64 88.71,387.54 88.26,387.09 87.99,386.29 87.90,385.13 73.90,385.13 73.81,389.53 73.54,393.27 73.09,396.35 72.46,398.77 71.65,400.54 70.66,401.65 78.89,412.98 82.19,412.16 84.69,412.31 87.76,412.84 91.40,413.74">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="C4" type="traffic_light" x="80.90" y="167.76" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_14_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_15_0 :C4_7_0 :C4_8_0 :C4_16_0 :C4_10_0 :C4_11_0 :C4_11_1 :C4_17_0" shape="73.90,185.50 87.90,185.50 88.26,183.54 88.71,183.09 89.34,182.99 90.15,183.24 91.14,183.85 99.37,172.52 97.99,171.08 97.89,170.45 98.18,169.88 98.86,169.38 99.93,168.94 95.61,155.62 91.40,156.89 87.76,157.79 84.69,158.32 82.19,158.47 80.26,158.25 78.89,157.65 70.66,168.98 72.46,171.86 73.09,174.28 73.54,177.36 73.81,181.10">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="C5" type="traffic_light" x="304.51" y="95.11" incLanes="C1C5_0 C1C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_1_0 :C5_14_0 :C5_3_0 :C5_4_0 :C5_4_1 :C5_15_0 :C5_7_0 :C5_8_0 :C5_16_0 :C5_10_0 :C5_11_0 :C5_11_1 :C5_17_0" shape="309.27,113.57 320.60,105.35 318.09,101.74 316.11,98.55 314.66,95.80 313.74,93.46 313.36,91.56 313.51,90.08 300.19,85.75 298.01,88.35 295.89,89.70 293.10,91.08 289.63,92.49 285.48,93.93 289.80,107.25 291.78,106.98 292.35,107.27 292.64,107.84 292.64,108.69 292.37,109.82 305.69,114.14 306.63,112.39 307.20,112.10 307.83,112.20 308.52,112.69">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11100001110000" foes="11101001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01101000000100" foes="01101100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001110000" foes="11100001110100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000000000000" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000110100" foes="00001100110110" cont="1"/>
    </junction>
    <junction id="D1" type="traffic_light" x="542.71" y="285.32" incLanes="D5D1_0 D5D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_0_1 :D1_9_0 :D1_3_0 :D1_3_1 :D1_5_0 :D1_6_0 :D1_7_0 :D1_7_1" shape="537.95,266.85 526.62,275.08 527.48,276.88 527.38,277.51 526.93,277.96 526.13,278.23 524.97,278.32 524.97,292.32 526.93,292.68 527.38,293.13 527.48,293.76 527.23,294.57 526.62,295.56 537.95,303.79 541.67,297.63 543.91,291.48 544.65,285.32 543.91,279.17 541.67,273.01">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D2" type="traffic_light" x="335.41" y="570.63" incLanes="D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_0_1 :D2_9_0 :D2_3_0 :D2_3_1 :D2_5_0 :D2_6_0 :D2_7_0 :D2_7_1" shape="351.50,560.39 340.17,552.17 338.73,553.54 338.10,553.64 337.53,553.35 337.03,552.67 336.59,551.60 323.27,555.92 323.54,557.90 323.25,558.47 322.68,558.76 321.83,558.76 320.70,558.49 316.38,571.81 323.38,573.45 329.93,573.67 336.01,572.48 341.63,569.87 346.80,565.84">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D3" type="traffic_light" x="0.00" y="461.65" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1" intLanes=":D3_0_0 :D3_0_1 :D3_9_0 :D3_3_0 :D3_3_1 :D3_5_0 :D3_6_0 :D3_7_0 :D3_7_1" shape="14.71,473.79 19.03,460.47 17.28,459.53 16.99,458.96 17.09,458.33 17.58,457.64 18.47,456.89 10.24,445.56 8.44,446.42 7.81,446.32 7.36,445.87 7.09,445.07 7.00,443.91 -7.00,443.91 -6.40,451.08 -4.59,457.38 -1.57,462.79 2.65,467.33 8.07,471.00">
        <request index="0" response="000000000" foes="000100000" cont="0"/>
        <request index="1" response="000000000" foes="000100000" cont="0"/>
        <request index="2" response="110000000" foes="110100000" cont="1"/>
        <request index="3" response="110000000" foes="110000000" cont="0"/>
        <request index="4" response="110000000" foes="110000000" cont="0"/>
        <request index="5" response="110000111" foes="110000111" cont="0"/>
        <request index="6" response="000000000" foes="000000000" cont="0"/>
        <request index="7" response="000000000" foes="000111100" cont="0"/>
        <request index="8" response="000000000" foes="000111100" cont="0"/>
    </junction>
    <junction id="D4" type="traffic_light" x="0.00" y="108.98" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1" intLanes=":D4_0_0 :D4_0_1 :D4_8_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_6_1" shape="-7.00,126.72 7.00,126.72 7.36,124.76 7.81,124.31 8.44,124.21 9.25,124.46 10.24,125.07 18.47,113.74 17.09,112.30 16.99,111.67 17.28,111.10 17.96,110.60 19.03,110.16 14.71,96.84 8.07,99.63 2.65,103.30 -1.57,107.84 -4.59,113.25 -6.40,119.55">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="D5" type="traffic_light" x="335.41" y="0.00" incLanes="D1D5_0 D1D5_1 D4D5_0 D4D5_1 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_1_0 :D5_1_1 :D5_3_0 :D5_3_1 :D5_9_0 :D5_6_0 :D5_6_1 :D5_8_0" shape="340.17,18.47 351.50,10.24 346.80,4.79 341.63,0.76 336.01,-1.85 329.93,-3.04 323.38,-2.82 316.38,-1.18 320.70,12.14 322.68,11.87 323.25,12.16 323.54,12.73 323.54,13.58 323.27,14.71 336.59,19.03 337.53,17.28 338.10,16.99 338.73,17.09 339.42,17.58">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="000000000" foes="111100000" cont="0"/>
        <request index="2" response="000000000" foes="111100000" cont="0"/>
        <request index="3" response="000000000" foes="100000000" cont="0"/>
        <request index="4" response="000000000" foes="100000000" cont="0"/>
        <request index="5" response="000000110" foes="100000110" cont="1"/>
        <request index="6" response="000000110" foes="000000110" cont="0"/>
        <request index="7" response="000000110" foes="000000110" cont="0"/>
        <request index="8" response="000111110" foes="000111110" cont="0"/>
    </junction>

    <junction id=":B1_9_0" type="internal" x="345.89" y="286.65" incLanes=":B1_2_0 B2B1_0 B2B1_1" intLanes=":B1_5_0 :B1_7_0 :B1_7_1"/>
    <junction id=":B2_8_0" type="internal" x="277.01" y="377.85" incLanes=":B2_5_0 C2B2_0 C2B2_1" intLanes=":B2_1_0 :B2_1_1 :B2_7_0"/>
    <junction id=":B3_8_0" type="internal" x="165.29" y="346.54" incLanes=":B3_2_0 C3B3_0 C3B3_1" intLanes=":B3_4_0 :B3_6_0 :B3_6_1"/>
    <junction id=":B4_8_0" type="internal" x="160.56" y="230.61" incLanes=":B4_2_0 C4B4_0 C4B4_1" intLanes=":B4_4_0 :B4_6_0 :B4_6_1"/>
    <junction id=":B5_9_0" type="internal" x="275.86" y="187.60" incLanes=":B5_5_0 B1B5_0 B1B5_1" intLanes=":B5_1_0 :B5_1_1 :B5_8_0"/>
    <junction id=":C1_14_0" type="internal" x="446.23" y="286.20" incLanes=":C1_3_0 B1C1_0 B1C1_1" intLanes=":C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_8_1 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_15_0" type="internal" x="436.28" y="277.72" incLanes=":C1_6_0 C2C1_0" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_8_0 :C1_8_1 :C1_10_0 :C1_11_0 :C1_12_0"/>
    <junction id=":C1_16_0" type="internal" x="428.99" y="284.44" incLanes=":C1_10_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_6_0 :C1_12_0 :C1_13_0"/>
    <junction id=":C1_17_0" type="internal" x="433.80" y="295.01" incLanes=":C1_13_0 C5C1_0 C5C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_8_0 :C1_8_1 :C1_10_0"/>
    <junction id=":C2_14_0" type="internal" x="304.76" y="479.15" incLanes=":C2_3_0 B2C2_0 B2C2_1" intLanes=":C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_8_1 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_15_0" type="internal" x="309.75" y="467.06" incLanes=":C2_6_0 C3C2_0" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_8_0 :C2_8_1 :C2_10_0 :C2_11_0 :C2_12_0"/>
    <junction id=":C2_16_0" type="internal" x="301.11" y="462.21" incLanes=":C2_10_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_1_1 :C2_5_0 :C2_6_0 :C2_12_0 :C2_13_0"/>
    <junction id=":C2_17_0" type="internal" x="292.54" y="470.05" incLanes=":C2_13_0 C1C2_0 C1C2_1" intLanes=":C2_1_0 :C2_1_1 :C2_3_0 :C2_4_0 :C2_5_0 :C2_8_0 :C2_8_1 :C2_10_0"/>
    <junction id=":C3_14_0" type="internal" x="90.57" y="405.24" incLanes=":C3_2_0 C4C3_0" intLanes=":C3_4_0 :C3_4_1 :C3_6_0 :C3_7_0 :C3_8_0 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_15_0" type="internal" x="92.51" y="395.52" incLanes=":C3_6_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_11_1"/>
    <junction id=":C3_16_0" type="internal" x="82.41" y="389.79" incLanes=":C3_9_0 C2C3_0 C2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_4_1 :C3_6_0 :C3_11_0 :C3_11_1 :C3_13_0"/>
    <junction id=":C3_17_0" type="internal" x="77.54" y="404.22" incLanes=":C3_13_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_4_1 :C3_8_0 :C3_9_0"/>
    <junction id=":C4_14_0" type="internal" x="81.64" y="177.69" incLanes=":C4_2_0 C5C4_0" intLanes=":C4_4_0 :C4_4_1 :C4_6_0 :C4_7_0 :C4_8_0 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_15_0" type="internal" x="91.48" y="176.53" incLanes=":C4_6_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0 :C4_11_1"/>
    <junction id=":C4_16_0" type="internal" x="93.80" y="165.16" incLanes=":C4_9_0 C3C4_0 C3C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_4_0 :C4_4_1 :C4_6_0 :C4_11_0 :C4_11_1 :C4_13_0"/>
    <junction id=":C4_17_0" type="internal" x="78.57" y="164.98" incLanes=":C4_13_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_4_1 :C4_8_0 :C4_9_0"/>
    <junction id=":C5_14_0" type="internal" x="310.97" y="106.58" incLanes=":C5_2_0 C4C5_0 C4C5_1" intLanes=":C5_4_0 :C5_4_1 :C5_6_0 :C5_7_0 :C5_8_0 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_15_0" type="internal" x="306.43" y="92.04" incLanes=":C5_6_0 B5C5_0 B5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0 :C5_11_1"/>
    <junction id=":C5_16_0" type="internal" x="295.29" y="98.88" incLanes=":C5_9_0 C1C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_4_0 :C5_4_1 :C5_6_0 :C5_11_0 :C5_11_1 :C5_13_0"/>
    <junction id=":C5_17_0" type="internal" x="299.43" y="107.88" incLanes=":C5_13_0 D5C5_0 D5C5_1" intLanes=":C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_4_1 :C5_8_0 :C5_9_0"/>
    <junction id=":D1_9_0" type="internal" x="536.46" y="276.45" incLanes=":D1_2_0 D2D1_0 D2D1_1" intLanes=":D1_5_0 :D1_7_0 :D1_7_1"/>
    <junction id=":D2_9_0" type="internal" x="341.91" y="561.94" incLanes=":D2_2_0 D3D2_0 D3D2_1" intLanes=":D2_5_0 :D2_7_0 :D2_7_1"/>
    <junction id=":D3_9_0" type="internal" x="10.27" y="465.15" incLanes=":D3_2_0 D4D3_0 D4D3_1" intLanes=":D3_5_0 :D3_7_0 :D3_7_1"/>
    <junction id=":D4_8_0" type="internal" x="-0.16" y="119.83" incLanes=":D4_2_0 D5D4_0 D5D4_1" intLanes=":D4_4_0 :D4_6_0 :D4_6_1"/>
    <junction id=":D5_9_0" type="internal" x="325.04" y="3.20" incLanes=":D5_5_0 D1D5_0 D1D5_1" intLanes=":D5_1_0 :D5_1_1 :D5_8_0"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="O"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_1" tl="B2" linkIndex="4" dir="r" state="O"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" tl="B5" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" tl="B5" linkIndex="1" dir="l" state="O"/>
    <connection from="B1B5" to="B5C5" fromLane="1" toLane="1" via=":B5_1_1" tl="B5" linkIndex="2" dir="l" state="O"/>
    <connection from="B1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_7_0" tl="C1" linkIndex="7" dir="r" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="s" state="O"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_8_1" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="l" state="o"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="O"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_1" tl="B1" linkIndex="8" dir="l" state="O"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="O"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_1" tl="B3" linkIndex="1" dir="r" state="O"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_7_0" tl="C2" linkIndex="7" dir="r" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_8_0" tl="C2" linkIndex="8" dir="s" state="O"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_8_1" tl="C2" linkIndex="9" dir="s" state="O"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="l" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" tl="B4" linkIndex="0" dir="r" state="O"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_0_1" tl="B4" linkIndex="1" dir="r" state="O"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="O"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_4_1" tl="C3" linkIndex="5" dir="s" state="O"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="l" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="l" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" tl="B5" linkIndex="6" dir="r" state="o"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_6_1" tl="B5" linkIndex="7" dir="r" state="o"/>
    <connection from="B4B5" to="B5B1" fromLane="1" toLane="1" via=":B5_8_0" tl="B5" linkIndex="8" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" tl="C4" linkIndex="3" dir="r" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" tl="C4" linkIndex="4" dir="s" state="O"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_4_1" tl="C4" linkIndex="5" dir="s" state="O"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_6_0" tl="C4" linkIndex="6" dir="l" state="o"/>
    <connection from="B5B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="B5B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_1" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="B5B1" to="B1B2" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" tl="B4" linkIndex="3" dir="r" state="o"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="l" state="o"/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_10_0" tl="C5" linkIndex="10" dir="r" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_11_0" tl="C5" linkIndex="11" dir="s" state="O"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_11_1" tl="C5" linkIndex="12" dir="s" state="O"/>
    <connection from="B5C5" to="C5C1" fromLane="1" toLane="1" via=":C5_13_0" tl="C5" linkIndex="13" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_1" tl="B1" linkIndex="1" dir="r" state="O"/>
    <connection from="C1B1" to="B1B5" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_4_0" tl="C2" linkIndex="4" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="L" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="l" state="o"/>
    <connection from="C1C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" tl="C5" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C5" to="C5C4" fromLane="0" toLane="1" via=":C5_1_0" tl="C5" linkIndex="1" dir="R" state="o"/>
    <connection from="C1C5" to="C5D5" fromLane="1" toLane="1" via=":C5_2_0" tl="C5" linkIndex="2" dir="l" state="o"/>
    <connection from="C1D1" to="D1D5" fromLane="0" toLane="0" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1D1" to="D1D5" fromLane="1" toLane="1" via=":D1_3_1" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" tl="B2" linkIndex="1" dir="l" state="O"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_1" tl="B2" linkIndex="2" dir="l" state="O"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_11_0" tl="C1" linkIndex="11" dir="r" state="o"/>
    <connection from="C2C1" to="C1C5" fromLane="0" toLane="1" via=":C1_12_0" tl="C1" linkIndex="12" dir="R" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_13_0" tl="C1" linkIndex="13" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="L" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_3_1" tl="D2" linkIndex="4" dir="r" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" tl="B3" linkIndex="5" dir="r" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_6_0" tl="B3" linkIndex="6" dir="l" state="O"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_1" tl="B3" linkIndex="7" dir="l" state="O"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_11_0" tl="C2" linkIndex="11" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="1" via=":C2_12_0" tl="C2" linkIndex="12" dir="R" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_13_0" tl="C2" linkIndex="13" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" tl="C4" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="L" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_3_1" tl="D3" linkIndex="4" dir="r" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" tl="B4" linkIndex="5" dir="r" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_6_0" tl="B4" linkIndex="6" dir="l" state="O"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_6_1" tl="B4" linkIndex="7" dir="l" state="O"/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" tl="C3" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="R" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="l" state="o"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_7_0" tl="C5" linkIndex="7" dir="r" state="o"/>
    <connection from="C4C5" to="C5C1" fromLane="1" toLane="1" via=":C5_8_0" tl="C5" linkIndex="8" dir="L" state="o"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_9_0" tl="C5" linkIndex="9" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_3_0" tl="D4" linkIndex="3" dir="r" state="o"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="l" state="o"/>
    <connection from="C5B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" tl="B5" linkIndex="3" dir="r" state="O"/>
    <connection from="C5B5" to="B5B1" fromLane="1" toLane="1" via=":B5_3_1" tl="B5" linkIndex="4" dir="r" state="O"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_5_0" tl="B5" linkIndex="5" dir="l" state="o"/>
    <connection from="C5C1" to="C1D1" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="C5C1" to="C1C2" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="L" state="o"/>
    <connection from="C5C1" to="C1B1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="l" state="o"/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_7_0" tl="C4" linkIndex="7" dir="r" state="o"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="1" via=":C4_8_0" tl="C4" linkIndex="8" dir="R" state="o"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_9_0" tl="C4" linkIndex="9" dir="l" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_6_0" tl="D5" linkIndex="6" dir="r" state="o"/>
    <connection from="C5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_6_1" tl="D5" linkIndex="7" dir="r" state="o"/>
    <connection from="C5D5" to="D5D1" fromLane="1" toLane="1" via=":D5_8_0" tl="D5" linkIndex="8" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="D1C1" to="C1C5" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" tl="D2" linkIndex="0" dir="L" state="O"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_0_1" tl="D2" linkIndex="1" dir="L" state="O"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D1D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" tl="D5" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" tl="D5" linkIndex="1" dir="R" state="O"/>
    <connection from="D1D5" to="D5D4" fromLane="1" toLane="1" via=":D5_1_1" tl="D5" linkIndex="2" dir="R" state="O"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="O"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_1" tl="C2" linkIndex="2" dir="s" state="O"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="O"/>
    <connection from="D2D1" to="D1D5" fromLane="0" toLane="0" via=":D1_7_0" tl="D1" linkIndex="7" dir="R" state="O"/>
    <connection from="D2D1" to="D1D5" fromLane="1" toLane="1" via=":D1_7_1" tl="D1" linkIndex="8" dir="R" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" tl="D3" linkIndex="0" dir="L" state="O"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_0_1" tl="D3" linkIndex="1" dir="L" state="O"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_10_0" tl="C3" linkIndex="10" dir="r" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_11_0" tl="C3" linkIndex="11" dir="s" state="O"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_11_1" tl="C3" linkIndex="12" dir="s" state="O"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_13_0" tl="C3" linkIndex="13" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_7_0" tl="D2" linkIndex="7" dir="R" state="O"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_7_1" tl="D2" linkIndex="8" dir="R" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_0_0" tl="D4" linkIndex="0" dir="L" state="O"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_0_1" tl="D4" linkIndex="1" dir="L" state="O"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="l" state="o"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_10_0" tl="C4" linkIndex="10" dir="r" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_11_0" tl="C4" linkIndex="11" dir="s" state="O"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_11_1" tl="C4" linkIndex="12" dir="s" state="O"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_13_0" tl="C4" linkIndex="13" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_7_0" tl="D3" linkIndex="7" dir="R" state="O"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_7_1" tl="D3" linkIndex="8" dir="R" state="O"/>
    <connection from="D4D5" to="D5D1" fromLane="0" toLane="0" via=":D5_3_0" tl="D5" linkIndex="3" dir="L" state="O"/>
    <connection from="D4D5" to="D5D1" fromLane="1" toLane="1" via=":D5_3_1" tl="D5" linkIndex="4" dir="L" state="O"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_5_0" tl="D5" linkIndex="5" dir="l" state="o"/>
    <connection from="D5C5" to="C5C1" fromLane="0" toLane="0" via=":C5_3_0" tl="C5" linkIndex="3" dir="r" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" tl="C5" linkIndex="4" dir="s" state="O"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_4_1" tl="C5" linkIndex="5" dir="s" state="O"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_6_0" tl="C5" linkIndex="6" dir="l" state="o"/>
    <connection from="D5D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="L" state="O"/>
    <connection from="D5D1" to="D1D2" fromLane="1" toLane="1" via=":D1_0_1" tl="D1" linkIndex="1" dir="L" state="O"/>
    <connection from="D5D1" to="D1C1" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_5_0" tl="D4" linkIndex="5" dir="r" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_6_0" tl="D4" linkIndex="6" dir="R" state="O"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_6_1" tl="D4" linkIndex="7" dir="R" state="O"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_2" to="B1B5" fromLane="0" toLane="1" via=":B1_9_0" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B3_2" to="B3B4" fromLane="0" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from=":B3_8" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B4_2" to="B4B5" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="1" via=":B5_9_0" dir="l" state="m"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B5_8" to="B5B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C5" fromLane="0" toLane="1" via=":C1_14_0" dir="l" state="m"/>
    <connection from=":C1_14" to="C1C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_7" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_12" to="C1C5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_3" to="C2C1" fromLane="0" toLane="1" via=":C2_14_0" dir="l" state="m"/>
    <connection from=":C2_14" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_5" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_7" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2D2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" via=":C2_16_0" dir="l" state="m"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_12" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="1" via=":C3_14_0" dir="l" state="m"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_6" to="C3C4" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C3_9" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="l" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_10" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3B3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C3_13" to="C3C2" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_14_0" dir="l" state="m"/>
    <connection from=":C4_14" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_6" to="C4C5" fromLane="0" toLane="1" via=":C4_15_0" dir="l" state="m"/>
    <connection from=":C4_15" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_7" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_8" to="C4C3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C4_9" to="C4D4" fromLane="0" toLane="1" via=":C4_16_0" dir="l" state="m"/>
    <connection from=":C4_16" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_10" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4B4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C4_13" to="C4C3" fromLane="0" toLane="1" via=":C4_17_0" dir="l" state="m"/>
    <connection from=":C4_17" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="1" via=":C5_14_0" dir="l" state="m"/>
    <connection from=":C5_14" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_6" to="C5C4" fromLane="0" toLane="1" via=":C5_15_0" dir="l" state="m"/>
    <connection from=":C5_15" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_8" to="C5C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="1" via=":C5_16_0" dir="l" state="m"/>
    <connection from=":C5_16" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_10" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5D5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C5_13" to="C5C1" fromLane="0" toLane="1" via=":C5_17_0" dir="l" state="m"/>
    <connection from=":C5_17" to="C5C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D1_2" to="D1C1" fromLane="0" toLane="1" via=":D1_9_0" dir="l" state="m"/>
    <connection from=":D1_9" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D5" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_7" to="D1D5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D2_2" to="D2C2" fromLane="0" toLane="1" via=":D2_9_0" dir="l" state="m"/>
    <connection from=":D2_9" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_7" to="D2D1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="1" via=":D3_9_0" dir="l" state="m"/>
    <connection from=":D3_9" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D3_5" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_7" to="D3D2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="1" via=":D4_8_0" dir="l" state="m"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_3" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_6" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_6" to="D4D3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":D5_3" to="D5D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_3" to="D5D1" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":D5_5" to="D5C5" fromLane="0" toLane="1" via=":D5_9_0" dir="l" state="m"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":D5_8" to="D5D1" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
