<?xml version='1.0'?>
<!DOCTYPE RockSimDocument [<!ENTITY n "Nose">]>
<RockSimDocument><DesignInformation><RocketDesign><Name>&n;</Name><Stage3Parts><NoseCone>
<Len>100</Len><BaseDia>25</BaseDia></NoseCone></Stage3Parts></RocketDesign></DesignInformation></RockSimDocument>
