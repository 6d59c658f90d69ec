<?xml version="1.0" encoding="UTF-8"?>
<!-- A DCC made by hand from the DCC 3.1.2 and D-SI 2.1.0 schemas (made up, for the tests): the
     calibration of a station's DMM by another laboratory, in a shape accelcal does not write:
     German and English texts, a receipt date, a contact with phone and street, an si:real and an
     si:realListXMLList instead of hybrids, a statement of the recalibration date, an empty comment,
     no embedded document. -->
<dcc:digitalCalibrationCertificate xmlns:dcc="https://ptb.de/dcc" xmlns:si="https://ptb.de/si" schemaVersion="3.1.2">
  <dcc:administrativeData>
    <dcc:dccSoftware>
      <dcc:software>
        <dcc:name><dcc:content>Example DCC editor</dcc:content></dcc:name>
        <dcc:release>2.4</dcc:release>
        <dcc:type>editor</dcc:type>
      </dcc:software>
    </dcc:dccSoftware>
    <dcc:coreData>
      <dcc:countryCodeISO3166_1>DE</dcc:countryCodeISO3166_1>
      <dcc:usedLangCodeISO639_1>de</dcc:usedLangCodeISO639_1>
      <dcc:usedLangCodeISO639_1>en</dcc:usedLangCodeISO639_1>
      <dcc:mandatoryLangCodeISO639_1>de</dcc:mandatoryLangCodeISO639_1>
      <dcc:uniqueIdentifier>NIM-DCV-2026-0412</dcc:uniqueIdentifier>
      <dcc:receiptDate>2026-09-14</dcc:receiptDate>
      <dcc:beginPerformanceDate>2026-09-21</dcc:beginPerformanceDate>
      <dcc:endPerformanceDate>2026-09-23</dcc:endPerformanceDate>
      <dcc:performanceLocation>laboratory</dcc:performanceLocation>
    </dcc:coreData>
    <dcc:items>
      <dcc:item id="dmm">
        <dcc:name>
          <dcc:content lang="de">Digitalmultimeter</dcc:content>
          <dcc:content lang="en">digital multimeter</dcc:content>
        </dcc:name>
        <dcc:manufacturer>
          <dcc:name><dcc:content>HEWLETT-PACKARD</dcc:content></dcc:name>
          <dcc:location><dcc:city>Palo Alto</dcc:city><dcc:countryCode>US</dcc:countryCode></dcc:location>
        </dcc:manufacturer>
        <dcc:model>34401A</dcc:model>
        <dcc:identifications>
          <dcc:identification>
            <dcc:issuer>manufacturer</dcc:issuer>
            <dcc:value>0</dcc:value>
            <dcc:name>
              <dcc:content lang="de">Seriennummer</dcc:content>
              <dcc:content lang="en">serial number</dcc:content>
            </dcc:name>
          </dcc:identification>
          <dcc:identification>
            <dcc:issuer>customer</dcc:issuer>
            <dcc:value>INV-0815</dcc:value>
          </dcc:identification>
        </dcc:identifications>
      </dcc:item>
    </dcc:items>
    <dcc:calibrationLaboratory>
      <dcc:calibrationLaboratoryCode>D-K-00000-01 (example)</dcc:calibrationLaboratoryCode>
      <dcc:contact>
        <dcc:name><dcc:content>Example National Metrology Institute</dcc:content></dcc:name>
        <dcc:eMail>dc@nmi.example</dcc:eMail>
        <dcc:phone>+49 0000 000000</dcc:phone>
        <dcc:location>
          <dcc:street>Beispielweg</dcc:street>
          <dcc:streetNo>1</dcc:streetNo>
          <dcc:postCode>00000</dcc:postCode>
          <dcc:city>Beispielstadt</dcc:city>
          <dcc:countryCode>DE</dcc:countryCode>
        </dcc:location>
      </dcc:contact>
    </dcc:calibrationLaboratory>
    <dcc:respPersons>
      <dcc:respPerson>
        <dcc:person>
          <dcc:name><dcc:content>Erika Beispiel</dcc:content></dcc:name>
          <dcc:eMail>erika.beispiel@nmi.example</dcc:eMail>
        </dcc:person>
        <dcc:role>Laborleiterin</dcc:role>
        <dcc:mainSigner>true</dcc:mainSigner>
        <dcc:cryptElectronicSignature>false</dcc:cryptElectronicSignature>
      </dcc:respPerson>
    </dcc:respPersons>
    <dcc:customer>
      <dcc:name><dcc:content>Example Inertial Sensor Calibration Laboratory</dcc:content></dcc:name>
      <dcc:eMail>calibration@lab.example</dcc:eMail>
      <dcc:location><dcc:city>Example City</dcc:city><dcc:countryCode>CN</dcc:countryCode></dcc:location>
    </dcc:customer>
    <dcc:statements>
      <dcc:statement refType="basic_traceability">
        <dcc:traceable>true</dcc:traceable>
        <dcc:declaration>
          <dcc:content lang="de">Die Messergebnisse sind auf nationale Normale rückgeführt.</dcc:content>
          <dcc:content lang="en">The results are traceable to national standards.</dcc:content>
        </dcc:declaration>
      </dcc:statement>
      <dcc:statement refType="basic_recalibration">
        <dcc:declaration>
          <dcc:content lang="de">Empfohlene Rekalibrierung</dcc:content>
          <dcc:content lang="en">Recommended recalibration</dcc:content>
        </dcc:declaration>
        <dcc:date>2027-09-30</dcc:date>
      </dcc:statement>
    </dcc:statements>
  </dcc:administrativeData>
  <dcc:measurementResults>
    <dcc:measurementResult>
      <dcc:name>
        <dcc:content lang="de">Gleichspannung</dcc:content>
        <dcc:content lang="en">DC voltage</dcc:content>
      </dcc:name>
      <dcc:usedMethods>
        <dcc:usedMethod>
          <dcc:name><dcc:content lang="en">comparison with a Josephson-referenced calibrator</dcc:content></dcc:name>
          <dcc:norm>EURAMET cg-15</dcc:norm>
        </dcc:usedMethod>
      </dcc:usedMethods>
      <dcc:influenceConditions>
        <dcc:influenceCondition>
          <dcc:name><dcc:content lang="en">ambient temperature</dcc:content></dcc:name>
          <dcc:data>
            <dcc:quantity>
              <si:real><si:value>23.0</si:value><si:unit>\degreecelsius</si:unit></si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:influenceCondition>
      </dcc:influenceConditions>
      <dcc:results>
        <dcc:result refType="voltage_100mV">
          <dcc:name>
            <dcc:content lang="de">Messabweichung im Bereich 100 mV</dcc:content>
            <dcc:content lang="en">error of indication, 100 mV range</dcc:content>
          </dcc:name>
          <dcc:data>
            <dcc:quantity>
              <dcc:name><dcc:content lang="en">at 100 mV</dcc:content></dcc:name>
              <si:real>
                <si:label>E</si:label>
                <si:value>1.2e-6</si:value>
                <si:unit>\volt</si:unit>
                <si:expandedUnc>
                  <si:uncertainty>0.8e-6</si:uncertainty>
                  <si:coverageFactor>2</si:coverageFactor>
                  <si:coverageProbability>0.95</si:coverageProbability>
                </si:expandedUnc>
              </si:real>
            </dcc:quantity>
          </dcc:data>
        </dcc:result>
        <dcc:result>
          <dcc:name><dcc:content lang="en">errors of indication, 1 V to 10 V ranges</dcc:content></dcc:name>
          <dcc:data>
            <dcc:list>
              <dcc:quantity>
                <dcc:name><dcc:content lang="en">at full scale</dcc:content></dcc:name>
                <si:realListXMLList>
                  <si:valueXMLList>-2.1e-6 4.5e-5</si:valueXMLList>
                  <si:unitXMLList>\volt</si:unitXMLList>
                  <si:expandedUncXMLList>
                    <si:uncertaintyXMLList>3e-6 2.2e-5</si:uncertaintyXMLList>
                    <si:coverageFactorXMLList>2</si:coverageFactorXMLList>
                    <si:coverageProbabilityXMLList>0.95</si:coverageProbabilityXMLList>
                  </si:expandedUncXMLList>
                </si:realListXMLList>
              </dcc:quantity>
            </dcc:list>
          </dcc:data>
        </dcc:result>
      </dcc:results>
    </dcc:measurementResult>
  </dcc:measurementResults>
  <dcc:comment/>
</dcc:digitalCalibrationCertificate>
