<?xml version="1.0" encoding="UTF-8"?>

<!-- Built by networks/build.py with Eclipse SUMO netconvert 1.28.0
     inputs: town.nod.xml town.edg.xml ../common.typ.xml
     options: no-internal-links=false roundabouts.guess=false no-turnarounds=true junctions.corner-detail=5 tls.default-type=static lefthand=false precision=2 -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="22.00,300.00" convBoundary="0.00,0.00,1347.00,700.00" origBoundary="-22.00,-300.00,1325.00,400.00" projParameter="!"/>

    <type id="ring1" priority="4" numLanes="1" speed="8.33" width="3.30"/>
    <type id="slow1" priority="2" numLanes="1" speed="8.33" width="3.30"/>
    <type id="town1" priority="2" numLanes="1" speed="13.89" width="3.30"/>
    <type id="town2" priority="3" numLanes="2" speed="13.89" width="3.30"/>

    <edge id=":cNE_0" function="internal">
        <lane id=":cNE_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="1223.65,696.70 1223.34,698.87 1222.41,700.41 1220.87,701.34 1218.70,701.65"/>
    </edge>
    <edge id=":cNE_1" function="internal">
        <lane id=":cNE_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="1218.70,698.35 1219.42,698.25 1219.94,697.94 1220.25,697.42 1220.35,696.70"/>
    </edge>
    <edge id=":cNW_0" function="internal">
        <lane id=":cNW_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="25.30,701.65 23.13,701.34 21.59,700.41 20.66,698.87 20.35,696.70"/>
    </edge>
    <edge id=":cNW_1" function="internal">
        <lane id=":cNW_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="23.65,696.70 23.75,697.42 24.06,697.94 24.58,698.25 25.30,698.35"/>
    </edge>
    <edge id=":cSW_0" function="internal">
        <lane id=":cSW_0_0" index="0" speed="6.17" length="7.98" width="3.30" shape="20.35,3.30 20.66,1.13 21.59,-0.41 23.13,-1.34 25.30,-1.65"/>
    </edge>
    <edge id=":cSW_1" function="internal">
        <lane id=":cSW_1_0" index="0" speed="3.96" length="2.66" width="3.30" shape="25.30,1.65 24.58,1.75 24.06,2.06 23.75,2.58 23.65,3.30"/>
    </edge>
    <edge id=":h_0" function="internal">
        <lane id=":h_0_0" index="0" speed="11.11" length="0.10" width="3.30" shape="1220.35,100.00 1220.35,100.00"/>
    </edge>
    <edge id=":h_1" function="internal">
        <lane id=":h_1_0" index="0" speed="11.11" length="0.10" width="3.30" shape="1223.65,100.00 1223.65,100.00"/>
    </edge>
    <edge id=":p1_0" function="internal">
        <lane id=":p1_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="429.30,701.65 414.70,701.65"/>
    </edge>
    <edge id=":p1_1" function="internal">
        <lane id=":p1_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="429.30,701.65 425.38,701.09 425.16,700.96"/>
    </edge>
    <edge id=":p1_6" function="internal">
        <lane id=":p1_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="425.16,700.96 422.59,699.41 420.91,696.62 420.35,692.70"/>
    </edge>
    <edge id=":p1_2" function="internal">
        <lane id=":p1_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="423.65,692.70 424.00,695.17 425.06,696.94 426.83,698.00 429.30,698.35"/>
    </edge>
    <edge id=":p1_3" function="internal">
        <lane id=":p1_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="423.65,692.70 423.09,696.62 421.41,699.41 418.62,701.09 414.70,701.65"/>
    </edge>
    <edge id=":p1_4" function="internal">
        <lane id=":p1_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="414.70,698.35 417.17,698.00 418.94,696.94 420.00,695.17 420.35,692.70"/>
    </edge>
    <edge id=":p1_5" function="internal">
        <lane id=":p1_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="414.70,698.35 429.30,698.35"/>
    </edge>
    <edge id=":p2_0" function="internal">
        <lane id=":p2_0_0" index="0" speed="13.89" length="14.60" width="3.30" shape="829.30,701.65 814.70,701.65"/>
    </edge>
    <edge id=":p2_1" function="internal">
        <lane id=":p2_1_0" index="0" speed="8.07" length="4.21" width="3.30" shape="829.30,701.65 825.38,701.09 825.16,700.96"/>
    </edge>
    <edge id=":p2_6" function="internal">
        <lane id=":p2_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="825.16,700.96 822.59,699.41 820.91,696.62 820.35,692.70"/>
    </edge>
    <edge id=":p2_2" function="internal">
        <lane id=":p2_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="823.65,692.70 824.00,695.17 825.06,696.94 826.83,698.00 829.30,698.35"/>
    </edge>
    <edge id=":p2_3" function="internal">
        <lane id=":p2_3_0" index="0" speed="8.07" length="14.43" width="3.30" shape="823.65,692.70 823.09,696.62 821.41,699.41 818.62,701.09 814.70,701.65"/>
    </edge>
    <edge id=":p2_4" function="internal">
        <lane id=":p2_4_0" index="0" speed="6.54" length="9.11" width="3.30" shape="814.70,698.35 817.17,698.00 818.94,696.94 820.00,695.17 820.35,692.70"/>
    </edge>
    <edge id=":p2_5" function="internal">
        <lane id=":p2_5_0" index="0" speed="13.89" length="14.60" width="3.30" shape="814.70,698.35 829.30,698.35"/>
    </edge>
    <edge id=":raE_0" function="internal">
        <lane id=":raE_0_0" index="0" speed="8.07" length="9.12" width="3.30" shape="48.53,304.95 46.48,305.27 44.63,306.23 42.98,307.83 41.54,310.06"/>
    </edge>
    <edge id=":raE_1" function="internal">
        <lane id=":raE_1_0" index="0" speed="8.07" length="9.12" width="3.30" shape="41.54,289.94 42.98,292.17 44.63,293.77 46.48,294.73 48.53,295.05"/>
        <lane id=":raE_1_1" index="1" speed="8.90" length="11.23" width="3.30" shape="41.54,289.94 43.63,293.62 45.49,296.25 47.12,297.82 48.53,298.35"/>
    </edge>
    <edge id=":raE_3" function="internal">
        <lane id=":raE_3_0" index="0" speed="8.33" length="20.96" width="3.30" shape="41.54,289.94 43.52,294.97 44.17,300.00 43.52,305.03 41.54,310.06"/>
    </edge>
    <edge id=":raN_0" function="internal">
        <lane id=":raN_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="20.35,327.24 20.02,325.07 19.02,323.29 17.37,321.88 15.05,320.85"/>
    </edge>
    <edge id=":raN_1" function="internal">
        <lane id=":raN_1_0" index="0" speed="7.32" length="8.95" width="3.30" shape="28.95,320.85 26.63,321.88 24.98,323.29 23.98,325.07 23.65,327.24"/>
    </edge>
    <edge id=":raN_2" function="internal">
        <lane id=":raN_2_0" index="0" speed="8.33" length="14.13" width="3.30" shape="28.95,320.85 25.44,321.70 22.00,321.98 18.56,321.70 15.05,320.85"/>
    </edge>
    <edge id=":raS_0" function="internal">
        <lane id=":raS_0_0" index="0" speed="7.32" length="8.95" width="3.30" shape="23.65,272.76 23.98,274.93 24.98,276.71 26.63,278.12 28.95,279.15"/>
    </edge>
    <edge id=":raS_1" function="internal">
        <lane id=":raS_1_0" index="0" speed="7.32" length="8.95" width="3.30" shape="15.05,279.15 17.37,278.12 19.02,276.71 20.02,274.93 20.35,272.76"/>
    </edge>
    <edge id=":raS_2" function="internal">
        <lane id=":raS_2_0" index="0" speed="8.33" length="14.13" width="3.30" shape="15.05,279.15 18.56,278.30 22.00,278.02 25.44,278.30 28.95,279.15"/>
    </edge>
    <edge id=":rbN_0" function="internal">
        <lane id=":rbN_0_0" index="0" speed="7.28" length="8.83" width="3.30" shape="1220.35,330.24 1220.02,328.14 1219.02,326.40 1217.36,325.02 1215.04,323.99"/>
    </edge>
    <edge id=":rbN_1" function="internal">
        <lane id=":rbN_1_0" index="0" speed="7.28" length="8.83" width="3.30" shape="1228.96,323.99 1226.64,325.02 1224.98,326.40 1223.98,328.14 1223.65,330.24"/>
    </edge>
    <edge id=":rbN_2" function="internal">
        <lane id=":rbN_2_0" index="0" speed="8.33" length="14.15" width="3.30" shape="1228.96,323.99 1225.44,324.85 1222.00,325.13 1218.56,324.85 1215.04,323.99"/>
    </edge>
    <edge id=":rbS_0" function="internal">
        <lane id=":rbS_0_0" index="0" speed="7.28" length="8.83" width="3.30" shape="1223.65,269.76 1223.98,271.86 1224.98,273.60 1226.64,274.98 1228.96,276.01"/>
    </edge>
    <edge id=":rbS_1" function="internal">
        <lane id=":rbS_1_0" index="0" speed="7.28" length="8.83" width="3.30" shape="1215.04,276.01 1217.36,274.98 1219.02,273.60 1220.02,271.86 1220.35,269.76"/>
    </edge>
    <edge id=":rbS_2" function="internal">
        <lane id=":rbS_2_0" index="0" speed="8.33" length="14.15" width="3.30" shape="1215.04,276.01 1218.56,275.15 1222.00,274.87 1225.44,275.15 1228.96,276.01"/>
    </edge>
    <edge id=":rbW_0" function="internal">
        <lane id=":rbW_0_0" index="0" speed="7.67" length="9.08" width="3.30" shape="1199.15,310.11 1197.93,307.85 1196.40,306.24 1194.54,305.27 1192.37,304.95"/>
        <lane id=":rbW_0_1" index="1" speed="8.49" length="11.29" width="3.30" shape="1199.15,310.11 1197.42,306.41 1195.72,303.77 1194.03,302.18 1192.37,301.65"/>
    </edge>
    <edge id=":rbW_2" function="internal">
        <lane id=":rbW_2_0" index="0" speed="8.33" length="20.50" width="3.30" shape="1199.15,310.11 1198.08,305.65 1197.73,300.00 1198.08,294.35 1199.15,289.89"/>
    </edge>
    <edge id=":rbW_3" function="internal">
        <lane id=":rbW_3_0" index="0" speed="7.67" length="9.08" width="3.30" shape="1192.37,295.05 1194.54,294.73 1196.40,293.76 1197.93,292.15 1199.15,289.89"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="420.35,7.30 420.00,4.83 418.94,3.06 417.17,2.00 414.70,1.65"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" speed="8.07" length="14.43" width="3.30" shape="420.35,7.30 420.91,3.38 422.59,0.59 425.38,-1.09 429.30,-1.65"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="429.30,1.65 426.83,2.00 425.06,3.06 424.00,4.83 423.65,7.30"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" speed="13.89" length="14.60" width="3.30" shape="429.30,1.65 414.70,1.65"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="414.70,-1.65 429.30,-1.65"/>
    </edge>
    <edge id=":s2_5" function="internal">
        <lane id=":s2_5_0" index="0" speed="8.07" length="4.21" width="3.30" shape="414.70,-1.65 418.62,-1.09 418.84,-0.96"/>
    </edge>
    <edge id=":s2_6" function="internal">
        <lane id=":s2_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="418.84,-0.96 421.41,0.59 423.09,3.38 423.65,7.30"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="820.35,7.30 820.00,4.83 818.94,3.06 817.17,2.00 814.70,1.65"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" speed="8.07" length="14.43" width="3.30" shape="820.35,7.30 820.91,3.38 822.59,0.59 825.38,-1.09 829.30,-1.65"/>
    </edge>
    <edge id=":s3_2" function="internal">
        <lane id=":s3_2_0" index="0" speed="6.54" length="9.11" width="3.30" shape="829.30,1.65 826.83,2.00 825.06,3.06 824.00,4.83 823.65,7.30"/>
    </edge>
    <edge id=":s3_3" function="internal">
        <lane id=":s3_3_0" index="0" speed="11.11" length="14.60" width="3.30" shape="829.30,1.65 814.70,1.65"/>
    </edge>
    <edge id=":s3_4" function="internal">
        <lane id=":s3_4_0" index="0" speed="11.11" length="14.60" width="3.30" shape="814.70,-1.65 829.30,-1.65"/>
    </edge>
    <edge id=":s3_5" function="internal">
        <lane id=":s3_5_0" index="0" speed="8.07" length="4.21" width="3.30" shape="814.70,-1.65 818.62,-1.09 818.84,-0.96"/>
    </edge>
    <edge id=":s3_6" function="internal">
        <lane id=":s3_6_0" index="0" speed="8.07" length="10.22" width="3.30" shape="818.84,-0.96 821.41,0.59 823.09,3.38 823.65,7.30"/>
    </edge>
    <edge id=":t1_0" function="internal">
        <lane id=":t1_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="420.35,310.60 420.00,308.13 418.94,306.36 417.17,305.30 414.70,304.95"/>
    </edge>
    <edge id=":t1_1" function="internal">
        <lane id=":t1_1_0" index="0" speed="13.89" length="21.20" width="3.30" shape="420.35,310.60 420.35,289.40"/>
    </edge>
    <edge id=":t1_2" function="internal">
        <lane id=":t1_2_0" index="0" speed="8.76" length="5.77" width="3.30" shape="420.35,310.60 420.91,305.24 421.06,304.89"/>
    </edge>
    <edge id=":t1_14" function="internal">
        <lane id=":t1_14_0" index="0" speed="8.76" length="11.41" width="3.30" shape="421.06,304.89 422.59,301.41 425.38,299.12 429.30,298.35"/>
    </edge>
    <edge id=":t1_3" function="internal">
        <lane id=":t1_3_0" index="0" speed="6.54" length="9.11" width="3.30" shape="429.30,304.95 426.83,305.30 425.06,306.36 424.00,308.13 423.65,310.60"/>
    </edge>
    <edge id=":t1_4" function="internal">
        <lane id=":t1_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="429.30,304.95 414.70,304.95"/>
        <lane id=":t1_4_1" index="1" speed="13.89" length="14.60" width="3.30" shape="429.30,301.65 414.70,301.65"/>
    </edge>
    <edge id=":t1_6" function="internal">
        <lane id=":t1_6_0" index="0" speed="8.76" length="3.83" width="3.30" shape="429.30,301.65 425.54,300.91"/>
    </edge>
    <edge id=":t1_15" function="internal">
        <lane id=":t1_15_0" index="0" speed="8.76" length="13.34" width="3.30" shape="425.54,300.91 425.38,300.88 422.59,298.59 420.91,294.76 420.35,289.40"/>
    </edge>
    <edge id=":t1_7" function="internal">
        <lane id=":t1_7_0" index="0" speed="6.54" length="9.11" width="3.30" shape="423.65,289.40 424.00,291.87 425.06,293.64 426.83,294.70 429.30,295.05"/>
    </edge>
    <edge id=":t1_8" function="internal">
        <lane id=":t1_8_0" index="0" speed="13.89" length="21.20" width="3.30" shape="423.65,289.40 423.65,310.60"/>
    </edge>
    <edge id=":t1_9" function="internal">
        <lane id=":t1_9_0" index="0" speed="8.76" length="5.77" width="3.30" shape="423.65,289.40 423.09,294.76 422.94,295.11"/>
    </edge>
    <edge id=":t1_16" function="internal">
        <lane id=":t1_16_0" index="0" speed="8.76" length="11.41" width="3.30" shape="422.94,295.11 421.41,298.59 418.62,300.88 414.70,301.65"/>
    </edge>
    <edge id=":t1_10" function="internal">
        <lane id=":t1_10_0" index="0" speed="6.54" length="9.11" width="3.30" shape="414.70,295.05 417.17,294.70 418.94,293.64 420.00,291.87 420.35,289.40"/>
    </edge>
    <edge id=":t1_11" function="internal">
        <lane id=":t1_11_0" index="0" speed="13.89" length="14.60" width="3.30" shape="414.70,295.05 429.30,295.05"/>
        <lane id=":t1_11_1" index="1" speed="13.89" length="14.60" width="3.30" shape="414.70,298.35 429.30,298.35"/>
    </edge>
    <edge id=":t1_13" function="internal">
        <lane id=":t1_13_0" index="0" speed="8.76" length="3.83" width="3.30" shape="414.70,298.35 418.46,299.09"/>
    </edge>
    <edge id=":t1_17" function="internal">
        <lane id=":t1_17_0" index="0" speed="8.76" length="13.34" width="3.30" shape="418.46,299.09 418.62,299.12 421.41,301.41 423.09,305.24 423.65,310.60"/>
    </edge>
    <edge id=":t2_0" function="internal">
        <lane id=":t2_0_0" index="0" speed="6.54" length="9.11" width="3.30" shape="820.35,310.60 820.00,308.13 818.94,306.36 817.17,305.30 814.70,304.95"/>
    </edge>
    <edge id=":t2_1" function="internal">
        <lane id=":t2_1_0" index="0" speed="13.89" length="21.20" width="3.30" shape="820.35,310.60 820.35,289.40"/>
    </edge>
    <edge id=":t2_2" function="internal">
        <lane id=":t2_2_0" index="0" speed="8.76" length="5.77" width="3.30" shape="820.35,310.60 820.91,305.24 821.06,304.89"/>
    </edge>
    <edge id=":t2_14" function="internal">
        <lane id=":t2_14_0" index="0" speed="8.76" length="11.41" width="3.30" shape="821.06,304.89 822.59,301.41 825.38,299.12 829.30,298.35"/>
    </edge>
    <edge id=":t2_3" function="internal">
        <lane id=":t2_3_0" index="0" speed="6.54" length="9.11" width="3.30" shape="829.30,304.95 826.83,305.30 825.06,306.36 824.00,308.13 823.65,310.60"/>
    </edge>
    <edge id=":t2_4" function="internal">
        <lane id=":t2_4_0" index="0" speed="13.89" length="14.60" width="3.30" shape="829.30,304.95 814.70,304.95"/>
        <lane id=":t2_4_1" index="1" speed="13.89" length="14.60" width="3.30" shape="829.30,301.65 814.70,301.65"/>
    </edge>
    <edge id=":t2_6" function="internal">
        <lane id=":t2_6_0" index="0" speed="8.76" length="3.83" width="3.30" shape="829.30,301.65 825.54,300.91"/>
    </edge>
    <edge id=":t2_15" function="internal">
        <lane id=":t2_15_0" index="0" speed="8.76" length="13.34" width="3.30" shape="825.54,300.91 825.38,300.88 822.59,298.59 820.91,294.76 820.35,289.40"/>
    </edge>
    <edge id=":t2_7" function="internal">
        <lane id=":t2_7_0" index="0" speed="6.54" length="9.11" width="3.30" shape="823.65,289.40 824.00,291.87 825.06,293.64 826.83,294.70 829.30,295.05"/>
    </edge>
    <edge id=":t2_8" function="internal">
        <lane id=":t2_8_0" index="0" speed="13.89" length="21.20" width="3.30" shape="823.65,289.40 823.65,310.60"/>
    </edge>
    <edge id=":t2_9" function="internal">
        <lane id=":t2_9_0" index="0" speed="8.76" length="5.77" width="3.30" shape="823.65,289.40 823.09,294.76 822.94,295.11"/>
    </edge>
    <edge id=":t2_16" function="internal">
        <lane id=":t2_16_0" index="0" speed="8.76" length="11.41" width="3.30" shape="822.94,295.11 821.41,298.59 818.62,300.88 814.70,301.65"/>
    </edge>
    <edge id=":t2_10" function="internal">
        <lane id=":t2_10_0" index="0" speed="6.54" length="9.11" width="3.30" shape="814.70,295.05 817.17,294.70 818.94,293.64 820.00,291.87 820.35,289.40"/>
    </edge>
    <edge id=":t2_11" function="internal">
        <lane id=":t2_11_0" index="0" speed="13.89" length="14.60" width="3.30" shape="814.70,295.05 829.30,295.05"/>
        <lane id=":t2_11_1" index="1" speed="13.89" length="14.60" width="3.30" shape="814.70,298.35 829.30,298.35"/>
    </edge>
    <edge id=":t2_13" function="internal">
        <lane id=":t2_13_0" index="0" speed="8.76" length="3.83" width="3.30" shape="814.70,298.35 818.46,299.09"/>
    </edge>
    <edge id=":t2_17" function="internal">
        <lane id=":t2_17_0" index="0" speed="8.76" length="13.34" width="3.30" shape="818.46,299.09 818.62,299.12 821.41,301.41 823.09,305.24 823.65,310.60"/>
    </edge>

    <edge id="cNE_p2" from="cNE" to="p2" priority="2" type="town1">
        <lane id="cNE_p2_0" index="0" speed="13.89" length="389.40" width="3.30" shape="1218.70,701.65 829.30,701.65"/>
    </edge>
    <edge id="cNE_rbN" from="cNE" to="rbN" priority="2" type="town1">
        <lane id="cNE_rbN_0" index="0" speed="13.89" length="366.46" width="3.30" shape="1220.35,696.70 1220.35,330.24"/>
    </edge>
    <edge id="cNW_p1" from="cNW" to="p1" priority="2" type="town1">
        <lane id="cNW_p1_0" index="0" speed="13.89" length="389.40" width="3.30" shape="25.30,698.35 414.70,698.35"/>
    </edge>
    <edge id="cNW_raN" from="cNW" to="raN" priority="2" type="town1">
        <lane id="cNW_raN_0" index="0" speed="13.89" length="369.46" width="3.30" shape="20.35,696.70 20.35,327.24"/>
    </edge>
    <edge id="cSW_raS" from="cSW" to="raS" priority="2" type="town1">
        <lane id="cSW_raS_0" index="0" speed="13.89" length="269.46" width="3.30" shape="23.65,3.30 23.65,272.76"/>
    </edge>
    <edge id="cSW_s2" from="cSW" to="s2" priority="2" type="town1">
        <lane id="cSW_s2_0" index="0" speed="13.89" length="389.40" width="3.30" shape="25.30,-1.65 414.70,-1.65"/>
    </edge>
    <edge id="h_rbS" from="h" to="rbS" priority="2" type="town1">
        <lane id="h_rbS_0" index="0" speed="13.89" length="169.76" width="3.30" shape="1223.65,100.00 1223.65,269.76"/>
    </edge>
    <edge id="h_s3" from="h" to="s3" priority="2" type="slow1" shape="1222.00,100.00 1222.00,80.00 1222.11,77.39 1222.46,74.79 1223.02,72.24 1223.81,69.74 1224.81,67.32 1226.02,65.00 1227.43,62.79 1229.02,60.72 1230.79,58.79 1232.72,57.02 1234.79,55.43 1237.00,54.02 1239.32,52.81 1241.74,51.81 1244.24,51.02 1246.79,50.46 1249.39,50.11 1252.00,50.00 1322.00,50.00 1324.18,49.90 1326.34,49.62 1328.47,49.15 1330.55,48.49 1332.57,47.66 1334.50,46.65 1336.34,45.48 1338.07,44.15 1339.68,42.68 1341.15,41.07 1342.48,39.34 1343.65,37.50 1344.66,35.57 1345.49,33.55 1346.15,31.47 1346.62,29.34 1346.90,27.18 1347.00,25.00 1346.90,22.82 1346.62,20.66 1346.15,18.53 1345.49,16.45 1344.66,14.43 1343.65,12.50 1342.48,10.66 1341.15,8.93 1339.68,7.32 1338.07,5.85 1336.34,4.52 1334.50,3.35 1332.57,2.34 1330.55,1.51 1328.47,0.85 1326.34,0.38 1324.18,0.10 1322.00,0.00 822.00,0.00">
        <lane id="h_s3_0" index="0" speed="8.33" length="705.73" width="3.30" shape="1220.35,100.00 1220.35,79.97 1220.46,77.24 1220.83,74.50 1221.42,71.81 1222.26,69.18 1223.31,66.62 1224.59,64.17 1226.08,61.84 1227.76,59.66 1229.62,57.62 1231.66,55.76 1233.84,54.08 1236.17,52.59 1238.62,51.31 1241.18,50.26 1243.81,49.42 1246.50,48.83 1249.24,48.46 1251.97,48.35 1321.96,48.35 1324.04,48.25 1326.06,47.99 1328.04,47.55 1329.99,46.94 1331.87,46.16 1333.67,45.22 1335.39,44.13 1337.01,42.88 1338.51,41.51 1339.88,40.01 1341.13,38.39 1342.22,36.67 1343.16,34.87 1343.94,32.99 1344.55,31.04 1344.99,29.06 1345.25,27.04 1345.35,25.00 1345.25,22.96 1344.99,20.94 1344.55,18.96 1343.94,17.01 1343.16,15.13 1342.22,13.33 1341.13,11.61 1339.88,9.99 1338.51,8.49 1337.01,7.12 1335.39,5.87 1333.67,4.78 1331.87,3.84 1329.99,3.06 1328.04,2.45 1326.06,2.01 1324.04,1.75 1321.96,1.65 829.30,1.65"/>
    </edge>
    <edge id="p1_cNW" from="p1" to="cNW" priority="2" type="town1">
        <lane id="p1_cNW_0" index="0" speed="13.89" length="389.40" width="3.30" shape="414.70,701.65 25.30,701.65"/>
    </edge>
    <edge id="p1_p2" from="p1" to="p2" priority="2" type="town1">
        <lane id="p1_p2_0" index="0" speed="13.89" length="385.40" width="3.30" shape="429.30,698.35 814.70,698.35"/>
    </edge>
    <edge id="p1_t1" from="p1" to="t1" priority="1" type="town1">
        <lane id="p1_t1_0" index="0" speed="13.89" length="382.10" width="3.30" shape="420.35,692.70 420.35,310.60"/>
    </edge>
    <edge id="p2_cNE" from="p2" to="cNE" priority="2" type="town1">
        <lane id="p2_cNE_0" index="0" speed="13.89" length="389.40" width="3.30" shape="829.30,698.35 1218.70,698.35"/>
    </edge>
    <edge id="p2_p1" from="p2" to="p1" priority="2" type="town1">
        <lane id="p2_p1_0" index="0" speed="13.89" length="385.40" width="3.30" shape="814.70,701.65 429.30,701.65"/>
    </edge>
    <edge id="p2_t2" from="p2" to="t2" priority="1" type="town1">
        <lane id="p2_t2_0" index="0" speed="13.89" length="382.10" width="3.30" shape="820.35,692.70 820.35,310.60"/>
    </edge>
    <edge id="raE_raN" from="raE" to="raN" priority="4" type="ring1" spreadType="center" shape="44.00,300.00 43.92,301.92 43.67,303.82 43.25,305.69 42.67,307.52 41.94,309.30 41.05,311.00 40.02,312.62 38.85,314.14 37.56,315.56 36.14,316.85 34.62,318.02 33.00,319.05 31.30,319.94 29.52,320.67 27.69,321.25 25.82,321.67 23.92,321.92 22.00,322.00">
        <lane id="raE_raN_0" index="0" speed="8.33" length="17.01" width="3.30" shape="41.54,310.06 41.05,311.00 40.02,312.62 38.85,314.14 37.56,315.56 36.14,316.85 34.62,318.02 33.00,319.05 31.30,319.94 29.52,320.67 28.95,320.85"/>
    </edge>
    <edge id="raE_t1" from="raE" to="t1" priority="3" type="town2">
        <lane id="raE_t1_0" index="0" speed="13.89" length="366.17" width="3.30" shape="48.53,295.05 414.70,295.05"/>
        <lane id="raE_t1_1" index="1" speed="13.89" length="366.17" width="3.30" shape="48.53,298.35 414.70,298.35"/>
    </edge>
    <edge id="raN_cNW" from="raN" to="cNW" priority="2" type="town1">
        <lane id="raN_cNW_0" index="0" speed="13.89" length="369.46" width="3.30" shape="23.65,327.24 23.65,696.70"/>
    </edge>
    <edge id="raN_raS" from="raN" to="raS" priority="4" type="ring1" spreadType="center" shape="22.00,322.00 20.08,321.92 18.18,321.67 16.31,321.25 14.48,320.67 12.70,319.94 11.00,319.05 9.38,318.02 7.86,316.85 6.44,315.56 5.15,314.14 3.98,312.62 2.95,311.00 2.06,309.30 1.33,307.52 0.75,305.69 0.33,303.82 0.08,301.92 0.00,300.00 0.08,298.08 0.33,296.18 0.75,294.31 1.33,292.48 2.06,290.70 2.95,289.00 3.98,287.38 5.15,285.86 6.44,284.44 7.86,283.15 9.38,281.98 11.00,280.95 12.70,280.06 14.48,279.33 16.31,278.75 18.18,278.33 20.08,278.08 22.00,278.00">
        <lane id="raN_raS_0" index="0" speed="8.33" length="54.93" width="3.30" shape="15.05,320.85 14.48,320.67 12.70,319.94 11.00,319.05 9.38,318.02 7.86,316.85 6.44,315.56 5.15,314.14 3.98,312.62 2.95,311.00 2.06,309.30 1.33,307.52 0.75,305.69 0.33,303.82 0.08,301.92 0.00,300.00 0.08,298.08 0.33,296.18 0.75,294.31 1.33,292.48 2.06,290.70 2.95,289.00 3.98,287.38 5.15,285.86 6.44,284.44 7.86,283.15 9.38,281.98 11.00,280.95 12.70,280.06 14.48,279.33 15.05,279.15"/>
    </edge>
    <edge id="raS_cSW" from="raS" to="cSW" priority="2" type="town1">
        <lane id="raS_cSW_0" index="0" speed="13.89" length="269.46" width="3.30" shape="20.35,272.76 20.35,3.30"/>
    </edge>
    <edge id="raS_raE" from="raS" to="raE" priority="4" type="ring1" spreadType="center" shape="22.00,278.00 23.92,278.08 25.82,278.33 27.69,278.75 29.52,279.33 31.30,280.06 33.00,280.95 34.62,281.98 36.14,283.15 37.56,284.44 38.85,285.86 40.02,287.38 41.05,289.00 41.94,290.70 42.67,292.48 43.25,294.31 43.67,296.18 43.92,298.08 44.00,300.00">
        <lane id="raS_raE_0" index="0" speed="8.33" length="17.01" width="3.30" shape="28.95,279.15 29.52,279.33 31.30,280.06 33.00,280.95 34.62,281.98 36.14,283.15 37.56,284.44 38.85,285.86 40.02,287.38 41.05,289.00 41.54,289.94"/>
    </edge>
    <edge id="rbN_cNE" from="rbN" to="cNE" priority="2" type="town1">
        <lane id="rbN_cNE_0" index="0" speed="13.89" length="366.46" width="3.30" shape="1223.65,330.24 1223.65,696.70"/>
    </edge>
    <edge id="rbN_rbW" from="rbN" to="rbW" priority="4" type="ring1" spreadType="center" shape="1222.00,325.00 1219.82,324.90 1217.66,324.62 1215.53,324.15 1213.45,323.49 1211.43,322.66 1209.50,321.65 1207.66,320.48 1205.93,319.15 1204.32,317.68 1202.85,316.07 1201.52,314.34 1200.35,312.50 1199.34,310.57 1198.51,308.55 1197.85,306.47 1197.38,304.34 1197.10,302.18 1197.00,300.00">
        <lane id="rbN_rbW_0" index="0" speed="8.33" length="21.79" width="3.30" shape="1215.04,323.99 1213.45,323.49 1211.43,322.66 1209.50,321.65 1207.66,320.48 1205.93,319.15 1204.32,317.68 1202.85,316.07 1201.52,314.34 1200.35,312.50 1199.34,310.57 1199.15,310.11"/>
    </edge>
    <edge id="rbS_h" from="rbS" to="h" priority="2" type="town1">
        <lane id="rbS_h_0" index="0" speed="13.89" length="169.76" width="3.30" shape="1220.35,269.76 1220.35,100.00"/>
    </edge>
    <edge id="rbS_rbN" from="rbS" to="rbN" priority="4" type="ring1" spreadType="center" shape="1222.00,275.00 1224.18,275.10 1226.34,275.38 1228.47,275.85 1230.55,276.51 1232.57,277.34 1234.50,278.35 1236.34,279.52 1238.07,280.85 1239.68,282.32 1241.15,283.93 1242.48,285.66 1243.65,287.50 1244.66,289.43 1245.49,291.45 1246.15,293.53 1246.62,295.66 1246.90,297.82 1247.00,300.00 1246.90,302.18 1246.62,304.34 1246.15,306.47 1245.49,308.55 1244.66,310.57 1243.65,312.50 1242.48,314.34 1241.15,316.07 1239.68,317.68 1238.07,319.15 1236.34,320.48 1234.50,321.65 1232.57,322.66 1230.55,323.49 1228.47,324.15 1226.34,324.62 1224.18,324.90 1222.00,325.00">
        <lane id="rbS_rbN_0" index="0" speed="8.33" length="64.40" width="3.30" shape="1228.96,276.01 1230.55,276.51 1232.57,277.34 1234.50,278.35 1236.34,279.52 1238.07,280.85 1239.68,282.32 1241.15,283.93 1242.48,285.66 1243.65,287.50 1244.66,289.43 1245.49,291.45 1246.15,293.53 1246.62,295.66 1246.90,297.82 1247.00,300.00 1246.90,302.18 1246.62,304.34 1246.15,306.47 1245.49,308.55 1244.66,310.57 1243.65,312.50 1242.48,314.34 1241.15,316.07 1239.68,317.68 1238.07,319.15 1236.34,320.48 1234.50,321.65 1232.57,322.66 1230.55,323.49 1228.96,323.99"/>
    </edge>
    <edge id="rbW_rbS" from="rbW" to="rbS" priority="4" type="ring1" spreadType="center" shape="1197.00,300.00 1197.10,297.82 1197.38,295.66 1197.85,293.53 1198.51,291.45 1199.34,289.43 1200.35,287.50 1201.52,285.66 1202.85,283.93 1204.32,282.32 1205.93,280.85 1207.66,279.52 1209.50,278.35 1211.43,277.34 1213.45,276.51 1215.53,275.85 1217.66,275.38 1219.82,275.10 1222.00,275.00">
        <lane id="rbW_rbS_0" index="0" speed="8.33" length="21.79" width="3.30" shape="1199.15,289.89 1199.34,289.43 1200.35,287.50 1201.52,285.66 1202.85,283.93 1204.32,282.32 1205.93,280.85 1207.66,279.52 1209.50,278.35 1211.43,277.34 1213.45,276.51 1215.04,276.01"/>
    </edge>
    <edge id="rbW_t2" from="rbW" to="t2" priority="3" type="town2">
        <lane id="rbW_t2_0" index="0" speed="13.89" length="363.07" width="3.30" shape="1192.37,304.95 829.30,304.95"/>
        <lane id="rbW_t2_1" index="1" speed="13.89" length="363.07" width="3.30" shape="1192.37,301.65 829.30,301.65"/>
    </edge>
    <edge id="s2_cSW" from="s2" to="cSW" priority="2" type="town1">
        <lane id="s2_cSW_0" index="0" speed="13.89" length="389.40" width="3.30" shape="414.70,1.65 25.30,1.65"/>
    </edge>
    <edge id="s2_s3" from="s2" to="s3" priority="2" type="town1">
        <lane id="s2_s3_0" index="0" speed="13.89" length="385.40" width="3.30" shape="429.30,-1.65 814.70,-1.65"/>
    </edge>
    <edge id="s2_t1" from="s2" to="t1" priority="1" type="town1">
        <lane id="s2_t1_0" index="0" speed="13.89" length="282.10" width="3.30" shape="423.65,7.30 423.65,289.40"/>
    </edge>
    <edge id="s3_h" from="s3" to="h" priority="2" type="slow1" shape="822.00,0.00 1322.00,0.00 1324.18,0.10 1326.34,0.38 1328.47,0.85 1330.55,1.51 1332.57,2.34 1334.50,3.35 1336.34,4.52 1338.07,5.85 1339.68,7.32 1341.15,8.93 1342.48,10.66 1343.65,12.50 1344.66,14.43 1345.49,16.45 1346.15,18.53 1346.62,20.66 1346.90,22.82 1347.00,25.00 1346.90,27.18 1346.62,29.34 1346.15,31.47 1345.49,33.55 1344.66,35.57 1343.65,37.50 1342.48,39.34 1341.15,41.07 1339.68,42.68 1338.07,44.15 1336.34,45.48 1334.50,46.65 1332.57,47.66 1330.55,48.49 1328.47,49.15 1326.34,49.62 1324.18,49.90 1322.00,50.00 1252.00,50.00 1249.39,50.11 1246.79,50.46 1244.24,51.02 1241.74,51.81 1239.32,52.81 1237.00,54.02 1234.79,55.43 1232.72,57.02 1230.79,58.79 1229.02,60.72 1227.43,62.79 1226.02,65.00 1224.81,67.32 1223.81,69.74 1223.02,72.24 1222.46,74.79 1222.11,77.39 1222.00,80.00 1222.00,100.00">
        <lane id="s3_h_0" index="0" speed="8.33" length="710.92" width="3.30" shape="829.30,-1.65 1322.04,-1.65 1324.32,-1.55 1326.62,-1.25 1328.90,-0.75 1331.11,-0.04 1333.27,0.84 1335.33,1.92 1337.29,3.17 1339.13,4.58 1340.85,6.15 1342.42,7.87 1343.83,9.71 1345.08,11.67 1346.16,13.73 1347.04,15.89 1347.75,18.10 1348.25,20.38 1348.55,22.68 1348.65,25.00 1348.55,27.32 1348.25,29.62 1347.75,31.90 1347.04,34.11 1346.16,36.27 1345.08,38.33 1343.83,40.29 1342.42,42.13 1340.85,43.85 1339.13,45.42 1337.29,46.83 1335.33,48.08 1333.27,49.16 1331.11,50.04 1328.90,50.75 1326.62,51.25 1324.32,51.55 1322.04,51.65 1252.03,51.65 1249.54,51.76 1247.08,52.09 1244.67,52.62 1242.30,53.36 1240.02,54.31 1237.83,55.45 1235.74,56.78 1233.78,58.28 1231.96,59.96 1230.28,61.78 1228.78,63.74 1227.45,65.83 1226.31,68.02 1225.36,70.30 1224.62,72.67 1224.09,75.08 1223.76,77.54 1223.65,80.03 1223.65,100.00"/>
    </edge>
    <edge id="s3_s2" from="s3" to="s2" priority="2" type="town1">
        <lane id="s3_s2_0" index="0" speed="13.89" length="385.40" width="3.30" shape="814.70,1.65 429.30,1.65"/>
    </edge>
    <edge id="s3_t2" from="s3" to="t2" priority="1" type="town1">
        <lane id="s3_t2_0" index="0" speed="13.89" length="282.10" width="3.30" shape="823.65,7.30 823.65,289.40"/>
    </edge>
    <edge id="t1_p1" from="t1" to="p1" priority="1" type="town1">
        <lane id="t1_p1_0" index="0" speed="13.89" length="382.10" width="3.30" shape="423.65,310.60 423.65,692.70"/>
    </edge>
    <edge id="t1_raE" from="t1" to="raE" priority="3" type="town2">
        <lane id="t1_raE_0" index="0" speed="13.89" length="366.17" width="3.30" shape="414.70,304.95 48.53,304.95"/>
        <lane id="t1_raE_1" index="1" speed="13.89" length="366.17" width="3.30" shape="414.70,301.65 48.53,301.65"/>
    </edge>
    <edge id="t1_s2" from="t1" to="s2" priority="1" type="town1">
        <lane id="t1_s2_0" index="0" speed="13.89" length="282.10" width="3.30" shape="420.35,289.40 420.35,7.30"/>
    </edge>
    <edge id="t1_t2" from="t1" to="t2" priority="3" type="town2">
        <lane id="t1_t2_0" index="0" speed="13.89" length="385.40" width="3.30" shape="429.30,295.05 814.70,295.05"/>
        <lane id="t1_t2_1" index="1" speed="13.89" length="385.40" width="3.30" shape="429.30,298.35 814.70,298.35"/>
    </edge>
    <edge id="t2_p2" from="t2" to="p2" priority="1" type="town1">
        <lane id="t2_p2_0" index="0" speed="13.89" length="382.10" width="3.30" shape="823.65,310.60 823.65,692.70"/>
    </edge>
    <edge id="t2_rbW" from="t2" to="rbW" priority="3" type="town2">
        <lane id="t2_rbW_0" index="0" speed="13.89" length="363.07" width="3.30" shape="829.30,295.05 1192.37,295.05"/>
        <lane id="t2_rbW_1" index="1" speed="13.89" length="363.07" width="3.30" shape="829.30,298.35 1192.37,298.35"/>
    </edge>
    <edge id="t2_s3" from="t2" to="s3" priority="1" type="town1">
        <lane id="t2_s3_0" index="0" speed="13.89" length="282.10" width="3.30" shape="820.35,289.40 820.35,7.30"/>
    </edge>
    <edge id="t2_t1" from="t2" to="t1" priority="3" type="town2">
        <lane id="t2_t1_0" index="0" speed="13.89" length="385.40" width="3.30" shape="814.70,304.95 429.30,304.95"/>
        <lane id="t2_t1_1" index="1" speed="13.89" length="385.40" width="3.30" shape="814.70,301.65 429.30,301.65"/>
    </edge>

    <tlLogic id="t1" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="t2" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="42" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="cNE" type="priority" x="1222.00" y="700.00" incLanes="rbN_cNE_0 p2_cNE_0" intLanes=":cNE_0_0 :cNE_1_0" shape="1225.30,696.70 1218.70,696.70 1218.70,703.30 1220.72,703.12 1222.37,702.57 1223.65,701.65 1224.57,700.37 1225.12,698.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cNW" type="priority" x="22.00" y="700.00" incLanes="p1_cNW_0 raN_cNW_0" intLanes=":cNW_0_0 :cNW_1_0" shape="25.30,703.30 25.30,696.70 18.70,696.70 18.88,698.72 19.43,700.37 20.35,701.65 21.63,702.57 23.28,703.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cSW" type="priority" x="22.00" y="0.00" incLanes="raS_cSW_0 s2_cSW_0" intLanes=":cSW_0_0 :cSW_1_0" shape="18.70,3.30 25.30,3.30 25.30,-3.30 23.28,-3.12 21.63,-2.57 20.35,-1.65 19.43,-0.37 18.88,1.28">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="h" type="priority" x="1222.00" y="100.00" incLanes="rbS_h_0 s3_h_0" intLanes=":h_0_0 :h_1_0" shape="1218.70,100.00 1225.30,100.00 1218.70,100.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p1" type="priority" x="422.00" y="700.00" incLanes="p2_p1_0 t1_p1_0 cNW_p1_0" intLanes=":p1_0_0 :p1_6_0 :p1_2_0 :p1_3_0 :p1_4_0 :p1_5_0" shape="429.30,703.30 429.30,696.70 427.08,696.26 426.30,695.70 425.74,694.92 425.41,693.92 425.30,692.70 418.70,692.70 418.26,694.92 417.70,695.70 416.92,696.26 415.92,696.59 414.70,696.70 414.70,703.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="p2" type="priority" x="822.00" y="700.00" incLanes="cNE_p2_0 t2_p2_0 p1_p2_0" intLanes=":p2_0_0 :p2_6_0 :p2_2_0 :p2_3_0 :p2_4_0 :p2_5_0" shape="829.30,703.30 829.30,696.70 827.08,696.26 826.30,695.70 825.74,694.92 825.41,693.92 825.30,692.70 818.70,692.70 818.26,694.92 817.70,695.70 816.92,696.26 815.92,696.59 814.70,696.70 814.70,703.30">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="raE" type="priority" x="44.00" y="300.00" incLanes="t1_raE_0 t1_raE_1 raS_raE_0" intLanes=":raE_0_0 :raE_1_0 :raE_1_1 :raE_3_0" shape="48.53,306.60 48.53,293.40 46.48,293.00 45.58,292.50 44.75,291.81 44.00,290.91 43.34,289.81 39.74,290.06 41.19,293.37 42.05,296.69 42.34,300.00 42.05,303.31 41.19,306.63 39.74,309.94 43.34,310.19 44.75,308.19 45.58,307.50 46.48,307.00 47.46,306.70">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="raN" type="priority" x="22.00" y="322.00" incLanes="cNW_raN_0 raE_raN_0" intLanes=":raN_0_0 :raN_1_0 :raN_2_0" shape="18.70,327.24 25.30,327.24 25.71,325.16 26.23,324.32 26.96,323.60 27.89,323.01 29.03,322.55 28.87,319.14 26.14,320.22 23.92,320.88 22.00,321.10 20.08,320.88 17.86,320.22 15.13,319.14 14.97,322.55 17.04,323.60 17.77,324.32 18.29,325.16 18.60,326.14">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="raS" type="priority" x="22.00" y="278.00" incLanes="cSW_raS_0 raN_raS_0" intLanes=":raS_0_0 :raS_1_0 :raS_2_0" shape="28.87,280.86 29.03,277.45 26.96,276.40 26.23,275.68 25.71,274.84 25.40,273.86 25.30,272.76 18.70,272.76 18.29,274.84 17.77,275.68 17.04,276.40 16.11,276.99 14.97,277.45 15.13,280.86 17.86,279.78 20.08,279.12 22.00,278.90 23.92,279.12 26.14,279.78">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rbN" type="priority" x="1222.00" y="325.00" incLanes="cNE_rbN_0 rbS_rbN_0" intLanes=":rbN_0_0 :rbN_1_0 :rbN_2_0" shape="1218.70,330.24 1225.30,330.24 1225.72,328.24 1226.24,327.43 1226.97,326.73 1227.90,326.15 1229.05,325.70 1228.87,322.29 1226.03,323.16 1223.85,323.68 1222.00,323.85 1220.15,323.68 1217.97,323.16 1215.13,322.29 1214.95,325.70 1217.03,326.73 1217.76,327.43 1218.28,328.24 1218.60,329.18">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rbS" type="priority" x="1222.00" y="275.00" incLanes="h_rbS_0 rbW_rbS_0" intLanes=":rbS_0_0 :rbS_1_0 :rbS_2_0" shape="1228.87,277.71 1229.05,274.30 1226.97,273.27 1226.24,272.57 1225.72,271.76 1225.40,270.82 1225.30,269.76 1218.70,269.76 1218.28,271.76 1217.76,272.57 1217.03,273.27 1216.10,273.85 1214.95,274.30 1215.13,277.71 1217.97,276.84 1220.15,276.32 1222.00,276.15 1223.85,276.32 1226.03,276.84">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rbW" type="priority" x="1197.00" y="300.00" incLanes="rbN_rbW_0 t2_rbW_0 t2_rbW_1" intLanes=":rbW_0_0 :rbW_0_1 :rbW_2_0 :rbW_3_0" shape="1197.41,310.22 1200.91,310.01 1199.45,306.67 1198.58,303.34 1198.29,300.00 1198.58,296.66 1199.45,293.33 1200.91,289.99 1197.41,289.78 1196.19,291.79 1195.41,292.50 1194.51,293.00 1193.50,293.30 1192.37,293.40 1192.37,306.60 1194.51,307.00 1195.41,307.50 1196.19,308.21 1196.86,309.11">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0100" foes="0100" cont="0"/>
    </junction>
    <junction id="s2" type="priority" x="422.00" y="0.00" incLanes="t1_s2_0 s3_s2_0 cSW_s2_0" intLanes=":s2_0_0 :s2_1_0 :s2_2_0 :s2_3_0 :s2_4_0 :s2_6_0" shape="418.70,7.30 425.30,7.30 425.74,5.08 426.30,4.30 427.08,3.74 428.08,3.41 429.30,3.30 429.30,-3.30 414.70,-3.30 414.70,3.30 416.92,3.74 417.70,4.30 418.26,5.08 418.59,6.08">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s3" type="priority" x="822.00" y="0.00" incLanes="t2_s3_0 h_s3_0 s2_s3_0" intLanes=":s3_0_0 :s3_1_0 :s3_2_0 :s3_3_0 :s3_4_0 :s3_6_0" shape="818.70,7.30 825.30,7.30 825.74,5.08 826.30,4.30 827.08,3.74 828.08,3.41 829.30,3.30 829.30,-3.30 814.70,-3.30 814.70,3.30 816.92,3.74 817.70,4.30 818.26,5.08 818.59,6.08">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="t1" type="traffic_light" x="422.00" y="300.00" incLanes="p1_t1_0 t2_t1_0 t2_t1_1 s2_t1_0 raE_t1_0 raE_t1_1" intLanes=":t1_0_0 :t1_1_0 :t1_14_0 :t1_3_0 :t1_4_0 :t1_4_1 :t1_15_0 :t1_7_0 :t1_8_0 :t1_16_0 :t1_10_0 :t1_11_0 :t1_11_1 :t1_17_0" shape="418.70,310.60 425.30,310.60 425.74,308.38 426.30,307.60 427.08,307.04 428.08,306.71 429.30,306.60 429.30,293.40 427.08,292.96 426.30,292.40 425.74,291.62 425.41,290.62 425.30,289.40 418.70,289.40 418.26,291.62 417.70,292.40 416.92,292.96 415.92,293.29 414.70,293.40 414.70,306.60 416.92,307.04 417.70,307.60 418.26,308.38 418.59,309.38">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="t2" type="traffic_light" x="822.00" y="300.00" incLanes="p2_t2_0 rbW_t2_0 rbW_t2_1 s3_t2_0 t1_t2_0 t1_t2_1" intLanes=":t2_0_0 :t2_1_0 :t2_14_0 :t2_3_0 :t2_4_0 :t2_4_1 :t2_15_0 :t2_7_0 :t2_8_0 :t2_16_0 :t2_10_0 :t2_11_0 :t2_11_1 :t2_17_0" shape="818.70,310.60 825.30,310.60 825.74,308.38 826.30,307.60 827.08,307.04 828.08,306.71 829.30,306.60 829.30,293.40 827.08,292.96 826.30,292.40 825.74,291.62 825.41,290.62 825.30,289.40 818.70,289.40 818.26,291.62 817.70,292.40 816.92,292.96 815.92,293.29 814.70,293.40 814.70,306.60 816.92,307.04 817.70,307.60 818.26,308.38 818.59,309.38">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>

    <junction id=":p1_6_0" type="internal" x="425.16" y="700.96" incLanes=":p1_1_0 cNW_p1_0" intLanes=":p1_3_0 :p1_4_0 :p1_5_0"/>
    <junction id=":p2_6_0" type="internal" x="825.16" y="700.96" incLanes=":p2_1_0 p1_p2_0" intLanes=":p2_3_0 :p2_4_0 :p2_5_0"/>
    <junction id=":s2_6_0" type="internal" x="418.84" y="-0.96" incLanes=":s2_5_0 s3_s2_0" intLanes=":s2_1_0 :s2_2_0 :s2_3_0"/>
    <junction id=":s3_6_0" type="internal" x="818.84" y="-0.96" incLanes=":s3_5_0 h_s3_0" intLanes=":s3_1_0 :s3_2_0 :s3_3_0"/>
    <junction id=":t1_14_0" type="internal" x="421.06" y="304.89" incLanes=":t1_2_0 s2_t1_0" intLanes=":t1_4_0 :t1_4_1 :t1_6_0 :t1_7_0 :t1_8_0 :t1_11_0 :t1_11_1 :t1_13_0"/>
    <junction id=":t1_15_0" type="internal" x="425.54" y="300.91" incLanes=":t1_6_0 raE_t1_0 raE_t1_1" intLanes=":t1_1_0 :t1_2_0 :t1_8_0 :t1_9_0 :t1_10_0 :t1_11_0 :t1_11_1"/>
    <junction id=":t1_16_0" type="internal" x="422.94" y="295.11" incLanes=":t1_9_0 p1_t1_0" intLanes=":t1_0_0 :t1_1_0 :t1_4_0 :t1_4_1 :t1_6_0 :t1_11_0 :t1_11_1 :t1_13_0"/>
    <junction id=":t1_17_0" type="internal" x="418.46" y="299.09" incLanes=":t1_13_0 t2_t1_0 t2_t1_1" intLanes=":t1_1_0 :t1_2_0 :t1_3_0 :t1_4_0 :t1_4_1 :t1_8_0 :t1_9_0"/>
    <junction id=":t2_14_0" type="internal" x="821.06" y="304.89" incLanes=":t2_2_0 s3_t2_0" intLanes=":t2_4_0 :t2_4_1 :t2_6_0 :t2_7_0 :t2_8_0 :t2_11_0 :t2_11_1 :t2_13_0"/>
    <junction id=":t2_15_0" type="internal" x="825.54" y="300.91" incLanes=":t2_6_0 t1_t2_0 t1_t2_1" intLanes=":t2_1_0 :t2_2_0 :t2_8_0 :t2_9_0 :t2_10_0 :t2_11_0 :t2_11_1"/>
    <junction id=":t2_16_0" type="internal" x="822.94" y="295.11" incLanes=":t2_9_0 p2_t2_0" intLanes=":t2_0_0 :t2_1_0 :t2_4_0 :t2_4_1 :t2_6_0 :t2_11_0 :t2_11_1 :t2_13_0"/>
    <junction id=":t2_17_0" type="internal" x="818.46" y="299.09" incLanes=":t2_13_0 rbW_t2_0 rbW_t2_1" intLanes=":t2_1_0 :t2_2_0 :t2_3_0 :t2_4_0 :t2_4_1 :t2_8_0 :t2_9_0"/>

    <connection from="cNE_p2" to="p2_p1" fromLane="0" toLane="0" via=":p2_0_0" dir="s" state="M"/>
    <connection from="cNE_p2" to="p2_t2" fromLane="0" toLane="0" via=":p2_1_0" dir="l" state="m"/>
    <connection from="cNE_rbN" to="rbN_rbW" fromLane="0" toLane="0" via=":rbN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="cNW_p1" to="p1_t1" fromLane="0" toLane="0" via=":p1_4_0" dir="r" state="M"/>
    <connection from="cNW_p1" to="p1_p2" fromLane="0" toLane="0" via=":p1_5_0" dir="s" state="M"/>
    <connection from="cNW_raN" to="raN_raS" fromLane="0" toLane="0" via=":raN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="cSW_raS" to="raS_raE" fromLane="0" toLane="0" via=":raS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="cSW_s2" to="s2_s3" fromLane="0" toLane="0" via=":s2_4_0" dir="s" state="M"/>
    <connection from="cSW_s2" to="s2_t1" fromLane="0" toLane="0" via=":s2_5_0" dir="l" state="m"/>
    <connection from="h_rbS" to="rbS_rbN" fromLane="0" toLane="0" via=":rbS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="h_s3" to="s3_t2" fromLane="0" toLane="0" via=":s3_2_0" dir="r" state="M"/>
    <connection from="h_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_3_0" dir="s" state="M"/>
    <connection from="p1_cNW" to="cNW_raN" fromLane="0" toLane="0" via=":cNW_0_0" dir="l" state="M"/>
    <connection from="p1_p2" to="p2_t2" fromLane="0" toLane="0" via=":p2_4_0" dir="r" state="M"/>
    <connection from="p1_p2" to="p2_cNE" fromLane="0" toLane="0" via=":p2_5_0" dir="s" state="M"/>
    <connection from="p1_t1" to="t1_raE" fromLane="0" toLane="0" via=":t1_0_0" tl="t1" linkIndex="0" dir="r" state="o"/>
    <connection from="p1_t1" to="t1_s2" fromLane="0" toLane="0" via=":t1_1_0" tl="t1" linkIndex="1" dir="s" state="o"/>
    <connection from="p1_t1" to="t1_t2" fromLane="0" toLane="1" via=":t1_2_0" tl="t1" linkIndex="2" dir="l" state="o"/>
    <connection from="p2_cNE" to="cNE_rbN" fromLane="0" toLane="0" via=":cNE_1_0" dir="r" state="M"/>
    <connection from="p2_p1" to="p1_cNW" fromLane="0" toLane="0" via=":p1_0_0" dir="s" state="M"/>
    <connection from="p2_p1" to="p1_t1" fromLane="0" toLane="0" via=":p1_1_0" dir="l" state="m"/>
    <connection from="p2_t2" to="t2_t1" fromLane="0" toLane="0" via=":t2_0_0" tl="t2" linkIndex="0" dir="r" state="o"/>
    <connection from="p2_t2" to="t2_s3" fromLane="0" toLane="0" via=":t2_1_0" tl="t2" linkIndex="1" dir="s" state="o"/>
    <connection from="p2_t2" to="t2_rbW" fromLane="0" toLane="1" via=":t2_2_0" tl="t2" linkIndex="2" dir="l" state="o"/>
    <connection from="raE_raN" to="raN_cNW" fromLane="0" toLane="0" via=":raN_1_0" dir="r" state="M"/>
    <connection from="raE_raN" to="raN_raS" fromLane="0" toLane="0" via=":raN_2_0" dir="s" state="M"/>
    <connection from="raE_t1" to="t1_s2" fromLane="0" toLane="0" via=":t1_10_0" tl="t1" linkIndex="10" dir="r" state="O"/>
    <connection from="raE_t1" to="t1_t2" fromLane="0" toLane="0" via=":t1_11_0" tl="t1" linkIndex="11" dir="s" state="O"/>
    <connection from="raE_t1" to="t1_t2" fromLane="1" toLane="1" via=":t1_11_1" tl="t1" linkIndex="12" dir="s" state="O"/>
    <connection from="raE_t1" to="t1_p1" fromLane="1" toLane="0" via=":t1_13_0" tl="t1" linkIndex="13" dir="l" state="o"/>
    <connection from="raN_cNW" to="cNW_p1" fromLane="0" toLane="0" via=":cNW_1_0" dir="r" state="M"/>
    <connection from="raN_raS" to="raS_cSW" fromLane="0" toLane="0" via=":raS_1_0" dir="r" state="M"/>
    <connection from="raN_raS" to="raS_raE" fromLane="0" toLane="0" via=":raS_2_0" dir="s" state="M"/>
    <connection from="raS_cSW" to="cSW_s2" fromLane="0" toLane="0" via=":cSW_0_0" dir="l" state="M"/>
    <connection from="raS_raE" to="raE_t1" fromLane="0" toLane="0" via=":raE_1_0" dir="r" state="M"/>
    <connection from="raS_raE" to="raE_t1" fromLane="0" toLane="1" via=":raE_1_1" dir="r" state="M"/>
    <connection from="raS_raE" to="raE_raN" fromLane="0" toLane="0" via=":raE_3_0" dir="s" state="M"/>
    <connection from="rbN_cNE" to="cNE_p2" fromLane="0" toLane="0" via=":cNE_0_0" dir="l" state="M"/>
    <connection from="rbN_rbW" to="rbW_t2" fromLane="0" toLane="0" via=":rbW_0_0" dir="r" state="M"/>
    <connection from="rbN_rbW" to="rbW_t2" fromLane="0" toLane="1" via=":rbW_0_1" dir="r" state="M"/>
    <connection from="rbN_rbW" to="rbW_rbS" fromLane="0" toLane="0" via=":rbW_2_0" dir="s" state="M"/>
    <connection from="rbS_h" to="h_s3" fromLane="0" toLane="0" via=":h_0_0" dir="s" state="M"/>
    <connection from="rbS_rbN" to="rbN_cNE" fromLane="0" toLane="0" via=":rbN_1_0" dir="r" state="M"/>
    <connection from="rbS_rbN" to="rbN_rbW" fromLane="0" toLane="0" via=":rbN_2_0" dir="s" state="M"/>
    <connection from="rbW_rbS" to="rbS_h" fromLane="0" toLane="0" via=":rbS_1_0" dir="r" state="M"/>
    <connection from="rbW_rbS" to="rbS_rbN" fromLane="0" toLane="0" via=":rbS_2_0" dir="s" state="M"/>
    <connection from="rbW_t2" to="t2_p2" fromLane="0" toLane="0" via=":t2_3_0" tl="t2" linkIndex="3" dir="r" state="O"/>
    <connection from="rbW_t2" to="t2_t1" fromLane="0" toLane="0" via=":t2_4_0" tl="t2" linkIndex="4" dir="s" state="O"/>
    <connection from="rbW_t2" to="t2_t1" fromLane="1" toLane="1" via=":t2_4_1" tl="t2" linkIndex="5" dir="s" state="O"/>
    <connection from="rbW_t2" to="t2_s3" fromLane="1" toLane="0" via=":t2_6_0" tl="t2" linkIndex="6" dir="l" state="o"/>
    <connection from="s2_cSW" to="cSW_raS" fromLane="0" toLane="0" via=":cSW_1_0" dir="r" state="M"/>
    <connection from="s2_s3" to="s3_h" fromLane="0" toLane="0" via=":s3_4_0" dir="s" state="M"/>
    <connection from="s2_s3" to="s3_t2" fromLane="0" toLane="0" via=":s3_5_0" dir="l" state="m"/>
    <connection from="s2_t1" to="t1_t2" fromLane="0" toLane="0" via=":t1_7_0" tl="t1" linkIndex="7" dir="r" state="o"/>
    <connection from="s2_t1" to="t1_p1" fromLane="0" toLane="0" via=":t1_8_0" tl="t1" linkIndex="8" dir="s" state="o"/>
    <connection from="s2_t1" to="t1_raE" fromLane="0" toLane="1" via=":t1_9_0" tl="t1" linkIndex="9" dir="l" state="o"/>
    <connection from="s3_h" to="h_rbS" fromLane="0" toLane="0" via=":h_1_0" dir="s" state="M"/>
    <connection from="s3_s2" to="s2_t1" fromLane="0" toLane="0" via=":s2_2_0" dir="r" state="M"/>
    <connection from="s3_s2" to="s2_cSW" fromLane="0" toLane="0" via=":s2_3_0" dir="s" state="M"/>
    <connection from="s3_t2" to="t2_rbW" fromLane="0" toLane="0" via=":t2_7_0" tl="t2" linkIndex="7" dir="r" state="o"/>
    <connection from="s3_t2" to="t2_p2" fromLane="0" toLane="0" via=":t2_8_0" tl="t2" linkIndex="8" dir="s" state="o"/>
    <connection from="s3_t2" to="t2_t1" fromLane="0" toLane="1" via=":t2_9_0" tl="t2" linkIndex="9" dir="l" state="o"/>
    <connection from="t1_p1" to="p1_p2" fromLane="0" toLane="0" via=":p1_2_0" dir="r" state="m"/>
    <connection from="t1_p1" to="p1_cNW" fromLane="0" toLane="0" via=":p1_3_0" dir="l" state="m"/>
    <connection from="t1_raE" to="raE_raN" fromLane="0" toLane="0" via=":raE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="t1_s2" to="s2_cSW" fromLane="0" toLane="0" via=":s2_0_0" dir="r" state="m"/>
    <connection from="t1_s2" to="s2_s3" fromLane="0" toLane="0" via=":s2_1_0" dir="l" state="m"/>
    <connection from="t1_t2" to="t2_s3" fromLane="0" toLane="0" via=":t2_10_0" tl="t2" linkIndex="10" dir="r" state="O"/>
    <connection from="t1_t2" to="t2_rbW" fromLane="0" toLane="0" via=":t2_11_0" tl="t2" linkIndex="11" dir="s" state="O"/>
    <connection from="t1_t2" to="t2_rbW" fromLane="1" toLane="1" via=":t2_11_1" tl="t2" linkIndex="12" dir="s" state="O"/>
    <connection from="t1_t2" to="t2_p2" fromLane="1" toLane="0" via=":t2_13_0" tl="t2" linkIndex="13" dir="l" state="o"/>
    <connection from="t2_p2" to="p2_cNE" fromLane="0" toLane="0" via=":p2_2_0" dir="r" state="m"/>
    <connection from="t2_p2" to="p2_p1" fromLane="0" toLane="0" via=":p2_3_0" dir="l" state="m"/>
    <connection from="t2_rbW" to="rbW_rbS" fromLane="0" toLane="0" via=":rbW_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="t2_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_0_0" dir="r" state="m"/>
    <connection from="t2_s3" to="s3_h" fromLane="0" toLane="0" via=":s3_1_0" dir="l" state="m"/>
    <connection from="t2_t1" to="t1_p1" fromLane="0" toLane="0" via=":t1_3_0" tl="t1" linkIndex="3" dir="r" state="O"/>
    <connection from="t2_t1" to="t1_raE" fromLane="0" toLane="0" via=":t1_4_0" tl="t1" linkIndex="4" dir="s" state="O"/>
    <connection from="t2_t1" to="t1_raE" fromLane="1" toLane="1" via=":t1_4_1" tl="t1" linkIndex="5" dir="s" state="O"/>
    <connection from="t2_t1" to="t1_s2" fromLane="1" toLane="0" via=":t1_6_0" tl="t1" linkIndex="6" dir="l" state="o"/>

    <connection from=":cNE_0" to="cNE_p2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cNE_1" to="cNE_rbN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cNW_0" to="cNW_raN" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cNW_1" to="cNW_p1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cSW_0" to="cSW_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cSW_1" to="cSW_raS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":h_0" to="h_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":h_1" to="h_rbS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p1_0" to="p1_cNW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p1_1" to="p1_t1" fromLane="0" toLane="0" via=":p1_6_0" dir="l" state="m"/>
    <connection from=":p1_6" to="p1_t1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":p1_2" to="p1_p2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":p1_3" to="p1_cNW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":p1_4" to="p1_t1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":p1_5" to="p1_p2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p2_0" to="p2_p1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p2_1" to="p2_t2" fromLane="0" toLane="0" via=":p2_6_0" dir="l" state="m"/>
    <connection from=":p2_6" to="p2_t2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":p2_2" to="p2_cNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":p2_3" to="p2_p1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":p2_4" to="p2_t2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":p2_5" to="p2_cNE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":raE_0" to="raE_raN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raE_1" to="raE_t1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raE_1" to="raE_t1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":raE_3" to="raE_raN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":raN_0" to="raN_raS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raN_1" to="raN_cNW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raN_2" to="raN_raS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":raS_0" to="raS_raE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raS_1" to="raS_cSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":raS_2" to="raS_raE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rbN_0" to="rbN_rbW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rbN_1" to="rbN_cNE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rbN_2" to="rbN_rbW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rbS_0" to="rbS_rbN" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rbS_1" to="rbS_h" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rbS_2" to="rbS_rbN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rbW_0" to="rbW_t2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rbW_0" to="rbW_t2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rbW_2" to="rbW_rbS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rbW_3" to="rbW_rbS" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_0" to="s2_cSW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_1" to="s2_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_2" to="s2_t1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_3" to="s2_cSW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_4" to="s2_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_5" to="s2_t1" fromLane="0" toLane="0" via=":s2_6_0" dir="l" state="m"/>
    <connection from=":s2_6" to="s2_t1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_0" to="s3_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_1" to="s3_h" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_2" to="s3_t2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_3" to="s3_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_4" to="s3_h" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_5" to="s3_t2" fromLane="0" toLane="0" via=":s3_6_0" dir="l" state="m"/>
    <connection from=":s3_6" to="s3_t2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":t1_0" to="t1_raE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t1_1" to="t1_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_2" to="t1_t2" fromLane="0" toLane="1" via=":t1_14_0" dir="l" state="m"/>
    <connection from=":t1_14" to="t1_t2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t1_3" to="t1_p1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t1_4" to="t1_raE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_4" to="t1_raE" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":t1_6" to="t1_s2" fromLane="0" toLane="0" via=":t1_15_0" dir="l" state="m"/>
    <connection from=":t1_15" to="t1_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":t1_7" to="t1_t2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t1_8" to="t1_p1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_9" to="t1_raE" fromLane="0" toLane="1" via=":t1_16_0" dir="l" state="m"/>
    <connection from=":t1_16" to="t1_raE" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t1_10" to="t1_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t1_11" to="t1_t2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t1_11" to="t1_t2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":t1_13" to="t1_p1" fromLane="0" toLane="0" via=":t1_17_0" dir="l" state="m"/>
    <connection from=":t1_17" to="t1_p1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":t2_0" to="t2_t1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t2_1" to="t2_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_2" to="t2_rbW" fromLane="0" toLane="1" via=":t2_14_0" dir="l" state="m"/>
    <connection from=":t2_14" to="t2_rbW" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t2_3" to="t2_p2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t2_4" to="t2_t1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_4" to="t2_t1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":t2_6" to="t2_s3" fromLane="0" toLane="0" via=":t2_15_0" dir="l" state="m"/>
    <connection from=":t2_15" to="t2_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":t2_7" to="t2_rbW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t2_8" to="t2_p2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_9" to="t2_t1" fromLane="0" toLane="1" via=":t2_16_0" dir="l" state="m"/>
    <connection from=":t2_16" to="t2_t1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":t2_10" to="t2_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":t2_11" to="t2_rbW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t2_11" to="t2_rbW" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":t2_13" to="t2_p2" fromLane="0" toLane="0" via=":t2_17_0" dir="l" state="m"/>
    <connection from=":t2_17" to="t2_p2" fromLane="0" toLane="0" dir="l" state="M"/>

    <roundabout nodes="raE raN raS" edges="raE_raN raN_raS raS_raE"/>
    <roundabout nodes="rbN rbS rbW" edges="rbN_rbW rbS_rbN rbW_rbS"/>

</net>
