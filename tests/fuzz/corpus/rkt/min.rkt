<RockSimDocument><DesignInformation><RocketDesign><Name>M</Name><Stage3Parts><NoseCone>
<Len>100</Len><BaseDia>25</BaseDia></NoseCone></Stage3Parts></RocketDesign></DesignInformation></RockSimDocument>
