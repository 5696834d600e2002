<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>CvCurves</name>
    <message>
        <source>hidden nodes</source>
        <translation>verdeckte Neuronen</translation>
    </message>
    <message>
        <source>normalised CV MSE</source>
        <translation>normierter CV-MSE</translation>
    </message>
    <message>
        <source>Stage 2: normalised CV MSE over node pairs (log10)</source>
        <translation>Stufe 2: normierter CV-MSE über Neuronenpaare (log10)</translation>
    </message>
    <message>
        <source>nodes, second hidden layer</source>
        <translation>Neuronen, zweite verdeckte Schicht</translation>
    </message>
    <message>
        <source>nodes, first hidden layer</source>
        <translation>Neuronen, erste verdeckte Schicht</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1: %2 %3 (target at most %4 %3)</source>
        <translation>%1: %2 %3 (Ziel höchstens %4 %3)</translation>
    </message>
    <message>
        <source>%1: %2 %3 (set %4 ± %5 %3)</source>
        <translation>%1: %2 %3 (Soll %4 ± %5 %3)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>hydrocast::report::Certificate</name>
    <message>
        <source>pass</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>NICHT BESTANDEN</translation>
    </message>
    <message>
        <source>outside the limit</source>
        <translation>außerhalb des Grenzwerts</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>nicht durchgeführt</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>crawling: the speed varies by more than the limit</source>
        <translation>Ruckgleiten: die Geschwindigkeit schwankt mehr als zulässig</translation>
    </message>
    <message>
        <source>not run: the plan stopped before this step</source>
        <translation>nicht durchgeführt: der Prüfplan wurde vor diesem Schritt beendet</translation>
    </message>
    <message>
        <source>stopped by the pressure alarm</source>
        <translation>vom Druckalarm gestoppt</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>cap-side pressure</source>
        <translation>Druck kolbenseitig</translation>
    </message>
    <message>
        <source>rod-side pressure</source>
        <translation>Druck stangenseitig</translation>
    </message>
    <message>
        <source>time to first movement</source>
        <translation>Zeit bis zur ersten Bewegung</translation>
    </message>
    <message>
        <source>pressure in the other chamber</source>
        <translation>Druck in der anderen Kammer</translation>
    </message>
    <message>
        <source>net starting pressure</source>
        <translation>Netto-Anlaufdruck</translation>
    </message>
    <message>
        <source>breakaway force</source>
        <translation>Losbrechkraft</translation>
    </message>
    <message>
        <source>mean pressure during the hold</source>
        <translation>mittlerer Druck während der Haltezeit</translation>
    </message>
    <message>
        <source>pressure drop during the hold</source>
        <translation>Druckabfall während der Haltezeit</translation>
    </message>
    <message>
        <source>movement during the hold</source>
        <translation>Bewegung während der Haltezeit</translation>
    </message>
    <message>
        <source>proof pressure</source>
        <translation>Prüfdruck</translation>
    </message>
    <message>
        <source>hold time</source>
        <translation>Haltezeit</translation>
    </message>
    <message>
        <source>external leakage</source>
        <translation>äußere Leckage</translation>
    </message>
    <message>
        <source>leakage</source>
        <translation>Leckage</translation>
    </message>
    <message>
        <source>pressure difference</source>
        <translation>Druckdifferenz</translation>
    </message>
    <message>
        <source>leakage coefficient</source>
        <translation>Leckagekoeffizient</translation>
    </message>
    <message>
        <source>evaluated over</source>
        <translation>ausgewertet über</translation>
    </message>
    <message>
        <source>creep speed</source>
        <translation>Kriechgeschwindigkeit</translation>
    </message>
    <message>
        <source>mean speed</source>
        <translation>mittlere Geschwindigkeit</translation>
    </message>
    <message>
        <source>speed variation (CV)</source>
        <translation>Geschwindigkeitsschwankung (VK)</translation>
    </message>
    <message>
        <source>extended end</source>
        <translation>ausgefahrene Endlage</translation>
    </message>
    <message>
        <source>retracted end</source>
        <translation>eingefahrene Endlage</translation>
    </message>
    <message>
        <source>pressure decay</source>
        <translation>Druckabfallmethode</translation>
    </message>
    <message>
        <source>settle (creep under load)</source>
        <translation>Setzmethode (Kriechen unter Last)</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>Ausfahren</translation>
    </message>
    <message>
        <source>retraction</source>
        <translation>Einfahren</translation>
    </message>
    <message>
        <source>at %1 MPa</source>
        <translation>bei %1 MPa</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>displacement</source>
        <translation>Weg</translation>
    </message>
    <message>
        <source>Trial run</source>
        <translation>Probelauf</translation>
    </message>
    <message>
        <source>Minimum starting pressure, extending</source>
        <translation>Mindestanlaufdruck, Ausfahren</translation>
    </message>
    <message>
        <source>Minimum starting pressure, retracting</source>
        <translation>Mindestanlaufdruck, Einfahren</translation>
    </message>
    <message>
        <source>Proof pressure</source>
        <translation>Prüfdruck</translation>
    </message>
    <message>
        <source>Internal leakage</source>
        <translation>Innere Leckage</translation>
    </message>
    <message>
        <source>Low-pressure run (crawling)</source>
        <translation>Niederdrucklauf (Ruckgleiten)</translation>
    </message>
    <message>
        <source>Load efficiency</source>
        <translation>Lastwirkungsgrad</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>Hub</translation>
    </message>
    <message>
        <source>Test certificate</source>
        <translation>Prüfbescheinigung</translation>
    </message>
    <message>
        <source>Cylinder serial number</source>
        <translation>Seriennummer des Zylinders</translation>
    </message>
    <message>
        <source>Cylinder type</source>
        <translation>Zylindertyp</translation>
    </message>
    <message>
        <source>Rated pressure</source>
        <translation>Nenndruck</translation>
    </message>
    <message>
        <source>Test rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Oil</source>
        <translation>Öl</translation>
    </message>
    <message>
        <source>Oil temperature</source>
        <translation>Öltemperatur</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Prüfer</translation>
    </message>
    <message>
        <source>Date of test</source>
        <translation>Prüfdatum</translation>
    </message>
    <message>
        <source>Test plan</source>
        <translation>Prüfplan</translation>
    </message>
    <message>
        <source>Overall verdict</source>
        <translation>Gesamtergebnis</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>Each step&apos;s measured value against the plan&apos;s limit.</source>
        <translation>Messwert jedes Schritts gegen den Grenzwert des Prüfplans.</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>Grenzwert</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Anmerkung</translation>
    </message>
    <message>
        <source>Value %1, limit %2: %3.</source>
        <translation>Wert %1, Grenzwert %2: %3.</translation>
    </message>
    <message>
        <source>Figures of the step.</source>
        <translation>Kennwerte des Schritts.</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Kennwert</translation>
    </message>
    <message>
        <source>Operator&apos;s entries</source>
        <translation>Eingaben des Prüfers</translation>
    </message>
    <message>
        <source>Question</source>
        <translation>Frage</translation>
    </message>
    <message>
        <source>Answer</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <source>Signature</source>
        <translation>Unterschrift</translation>
    </message>
    <message>
        <source>Tested by: %1          Signature: ____________________          Date: %2</source>
        <translation>Geprüft von: %1          Unterschrift: ____________________          Datum: %2</translation>
    </message>
</context>
<context>
    <name>hydrocast::report::Writer</name>
    <message>
        <source>page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::AcceptanceDialog</name>
    <message>
        <source>Acceptance test</source>
        <translation>Abnahmeprüfung</translation>
    </message>
    <message>
        <source>e.g. HC-50-0001</source>
        <translation>z. B. HC-50-0001</translation>
    </message>
    <message>
        <source>Plan file…</source>
        <translation>Prüfplan-Datei…</translation>
    </message>
    <message>
        <source>Cylinder serial number</source>
        <translation>Seriennummer des Zylinders</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Prüfer</translation>
    </message>
    <message>
        <source>Test plan</source>
        <translation>Prüfplan</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Campaign file</source>
        <translation>Kampagnendatei</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>Grenzwert</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Anmerkung</translation>
    </message>
    <message>
        <source>The operator</source>
        <translation>Der Prüfer</translation>
    </message>
    <message>
        <source>Confirm</source>
        <translation>Bestätigen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Certificate…</source>
        <translation>Prüfbescheinigung…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Acceptance plan</source>
        <translation>Abnahmeprüfplan</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>Prüfpläne (*.json)</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Test certificate</source>
        <translation>Prüfbescheinigung</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>done</source>
        <translation>erledigt</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>wartet</translation>
    </message>
    <message>
        <source>Enter the cylinder&apos;s serial number.</source>
        <translation>Seriennummer des Zylinders eingeben.</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>nicht durchgeführt</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>bestanden</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>NICHT BESTANDEN</translation>
    </message>
    <message>
        <source>The cylinder passed.</source>
        <translation>Der Zylinder hat bestanden.</translation>
    </message>
    <message>
        <source>The cylinder FAILED.</source>
        <translation>Der Zylinder hat NICHT bestanden.</translation>
    </message>
    <message>
        <source>Campaign: %1</source>
        <translation>Kampagne: %1</translation>
    </message>
    <message>
        <source>Cannot write the certificate: %1</source>
        <translation>Die Prüfbescheinigung kann nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Certificate written: %1</source>
        <translation>Prüfbescheinigung geschrieben: %1</translation>
    </message>
    <message>
        <source>Resume interrupted run</source>
        <translation>Unterbrochene Prüfung fortsetzen</translation>
    </message>
    <message>
        <source>An interrupted run of cylinder %1 is in this campaign&apos;s file (%2 of %3 steps finished): Resume continues it, Start begins afresh.</source>
        <translation>In der Datei dieser Kampagne liegt eine unterbrochene Prüfung des Zylinders %1 (%2 von %3 Schritten erledigt): Fortsetzen setzt sie fort, Starten beginnt neu.</translation>
    </message>
    <message>
        <source>Run on</source>
        <translation>Ausführen auf</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::AcceptanceRunner</name>
    <message>
        <source>An acceptance run is running already.</source>
        <translation>Eine Abnahmeprüfung läuft bereits.</translation>
    </message>
    <message>
        <source>The plan cannot run on this rig: %1</source>
        <translation>Der Prüfplan ist auf diesem Prüfstand nicht ausführbar: %1</translation>
    </message>
    <message>
        <source>Choose a new campaign file (this one exists): %1</source>
        <translation>Eine neue Kampagnendatei wählen (diese gibt es schon): %1</translation>
    </message>
    <message>
        <source>Serial line %1, %2 Bd</source>
        <translation>Serielle Leitung %1, %2 Bd</translation>
    </message>
    <message>
        <source>Modbus RTU %1</source>
        <translation>Modbus RTU %1</translation>
    </message>
    <message>
        <source>Simulated rig (in process)</source>
        <translation>Simulierter Prüfstand (im Programm)</translation>
    </message>
    <message>
        <source>Choose the serial port of the rig.</source>
        <translation>Wählen Sie die serielle Schnittstelle des Prüfstands.</translation>
    </message>
    <message>
        <source>%1 (%2). The steps finished are kept; Resume continues the run.</source>
        <translation>%1 (%2). Die abgeschlossenen Schritte bleiben erhalten; „Fortsetzen“ setzt den Lauf fort.</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ChartView</name>
    <message>
        <source>Cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Save as .png or .svg: %1</source>
        <translation>Als .png oder .svg speichern: %1</translation>
    </message>
    <message>
        <source>Copy chart</source>
        <translation>Diagramm kopieren</translation>
    </message>
    <message>
        <source>Save chart</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <source>Save as PNG…</source>
        <translation>Als PNG speichern…</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Save as SVG…</source>
        <translation>Als SVG speichern…</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Reset zoom (Home)</source>
        <translation>Zoom zurücksetzen (Pos1)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ChecklistPage</name>
    <message>
        <source>Tick every item when it is done on the rig.</source>
        <translation>Jeden Punkt abhaken, sobald er am Prüfstand erledigt ist.</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::EventLogModel</name>
    <message>
        <source>Device time (s)</source>
        <translation>Gerätezeit (s)</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>Zeit (UTC)</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ExperimentRun</name>
    <message>
        <source>run resumed at condition %1 of %2</source>
        <translation>Versuchslauf bei Bedingung %1 von %2 fortgesetzt</translation>
    </message>
    <message>
        <source>run started: %1 conditions</source>
        <translation>Versuchslauf gestartet: %1 Bedingungen</translation>
    </message>
    <message>
        <source>operator confirmed: %1</source>
        <translation>vom Bediener bestätigt: %1</translation>
    </message>
    <message>
        <source>Ready to run the test matrix.</source>
        <translation>Bereit, die Versuchsmatrix abzufahren.</translation>
    </message>
    <message>
        <source>The test matrix is done.</source>
        <translation>Die Versuchsmatrix ist abgeschlossen.</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>Angehalten: %1</translation>
    </message>
    <message>
        <source>Set relief valve 25 to %1 MPa, extend load cylinder 16 against rod 12 (valve 17) and retract cylinder 12 (valve 7).</source>
        <translation>Druckbegrenzungsventil 25 auf %1 MPa einstellen, Lastzylinder 16 gegen die Kolbenstange von Zylinder 12 ausfahren (Ventil 17) und Zylinder 12 einfahren (Ventil 7).</translation>
    </message>
    <message>
        <source>Centre valves 7 and 17; close throttle valve 9 and set speed-control valve 8 to %1 L/min.</source>
        <translation>Ventile 7 und 17 in Mittelstellung; Drosselventil 9 schließen und Stromregelventil 8 auf %1 L/min einstellen.</translation>
    </message>
    <message>
        <source>Centre valves 7 and 17; set throttle valve 9 to %1 L/min (valve 8 open).</source>
        <translation>Ventile 7 und 17 in Mittelstellung; Drosselventil 9 auf %1 L/min einstellen (Ventil 8 offen).</translation>
    </message>
    <message>
        <source>Hold the oil at %1 °C (heater) and wait until the temperature is in tolerance.</source>
        <translation>Öl auf %1 °C halten (Heizung) und warten, bis die Temperatur in der Toleranz liegt.</translation>
    </message>
    <message>
        <source>Extend cylinder 12 through directional valve 7; the stroke is being recorded.</source>
        <translation>Zylinder 12 über Wegeventil 7 ausfahren; der Hub wird aufgezeichnet.</translation>
    </message>
    <message>
        <source>condition %1: relief valve 25 set to %2 MPa, heater to %3 °C</source>
        <translation>Bedingung %1: Druckbegrenzungsventil 25 auf %2 MPa, Heizung auf %3 °C</translation>
    </message>
    <message>
        <source>valve 17 extend load cylinder, valve 7 retract cylinder 12</source>
        <translation>Ventil 17 Lastzylinder ausfahren, Ventil 7 Zylinder 12 einfahren</translation>
    </message>
    <message>
        <source>run finished: %1 strokes</source>
        <translation>Versuchslauf beendet: %1 Hübe</translation>
    </message>
    <message>
        <source>aborted: %1</source>
        <translation>abgebrochen: %1</translation>
    </message>
    <message>
        <source>run paused: %1</source>
        <translation>Versuchslauf angehalten: %1</translation>
    </message>
    <message>
        <source>run resumed</source>
        <translation>Versuchslauf fortgesetzt</translation>
    </message>
    <message>
        <source>superseded</source>
        <translation>ersetzt</translation>
    </message>
    <message>
        <source>stroke %1 (condition %2) to be redone</source>
        <translation>Hub %1 (Bedingung %2) wird wiederholt</translation>
    </message>
    <message>
        <source>aborted: redone at the operator&apos;s request</source>
        <translation>abgebrochen: auf Wunsch des Bedieners wiederholt</translation>
    </message>
    <message>
        <source>condition restarted at the operator&apos;s request</source>
        <translation>Bedingung auf Wunsch des Bedieners neu gestartet</translation>
    </message>
    <message>
        <source>aborted: skipped at the operator&apos;s request</source>
        <translation>abgebrochen: auf Wunsch des Bedieners übersprungen</translation>
    </message>
    <message>
        <source>condition %1 skipped</source>
        <translation>Bedingung %1 übersprungen</translation>
    </message>
    <message>
        <source>link lost: %1</source>
        <translation>Verbindung verloren: %1</translation>
    </message>
    <message>
        <source>the link to the DAQ was lost (%1)</source>
        <translation>die Verbindung zur Messdatenerfassung ist verloren (%1)</translation>
    </message>
    <message>
        <source>link restored</source>
        <translation>Verbindung wiederhergestellt</translation>
    </message>
    <message>
        <source>emergency stop (%1)</source>
        <translation>NOT-HALT (%1)</translation>
    </message>
    <message>
        <source>Displacement x</source>
        <translation>Weg x</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>Oil temperature T</source>
        <translation>Öltemperatur T</translation>
    </message>
    <message>
        <source>°C</source>
        <translation>°C</translation>
    </message>
    <message>
        <source>Inlet flow Qs</source>
        <translation>Zulaufvolumenstrom Qs</translation>
    </message>
    <message>
        <source>L/min</source>
        <translation>L/min</translation>
    </message>
    <message>
        <source>cylinder 12 did not reach the retracted end in 20 s</source>
        <translation>Zylinder 12 hat die eingefahrene Endlage nicht in 20 s erreicht</translation>
    </message>
    <message>
        <source>speed-control valve 8 set to %1 L/min</source>
        <translation>Stromregelventil 8 auf %1 L/min eingestellt</translation>
    </message>
    <message>
        <source>throttle valve 9 set to %1 L/min</source>
        <translation>Drosselventil 9 auf %1 L/min eingestellt</translation>
    </message>
    <message>
        <source>directional valve 7 to extend</source>
        <translation>Wegeventil 7 auf Ausfahren</translation>
    </message>
    <message>
        <source>directional valve 7 to centre</source>
        <translation>Wegeventil 7 in Mittelstellung</translation>
    </message>
    <message>
        <source>Stroke %1 (condition %2): complete, %3 samples</source>
        <translation>Hub %1 (Bedingung %2): vollständig, %3 Messwerte</translation>
    </message>
    <message>
        <source>Stroke %1 (condition %2): rejected, %3</source>
        <translation>Hub %1 (Bedingung %2): verworfen, %3</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ExperimentWizard</name>
    <message>
        <source>Experiment – %1</source>
        <translation>Versuch – %1</translation>
    </message>
    <message>
        <source>Step 1: components</source>
        <translation>Schritt 1: Komponenten</translation>
    </message>
    <message>
        <source>Components and connectors checked</source>
        <translation>Komponenten und Anschlüsse geprüft</translation>
    </message>
    <message>
        <source>Valves 8 and 9 open</source>
        <translation>Ventile 8 und 9 offen</translation>
    </message>
    <message>
        <source>Cylinder 12 retracted</source>
        <translation>Zylinder 12 eingefahren</translation>
    </message>
    <message>
        <source>Step 2: filling</source>
        <translation>Schritt 2: Befüllen</translation>
    </message>
    <message>
        <source>Both relief valves released, pump 3 started</source>
        <translation>Beide Druckbegrenzungsventile entlastet, Pumpe 3 gestartet</translation>
    </message>
    <message>
        <source>Relief valves 23 and 25 set to 12 MPa</source>
        <translation>Druckbegrenzungsventile 23 und 25 auf 12 MPa eingestellt</translation>
    </message>
    <message>
        <source>Both cylinders extended and retracted several times (filled)</source>
        <translation>Beide Zylinder mehrmals aus- und eingefahren (befüllt)</translation>
    </message>
    <message>
        <source>Step 3: sensors and DAQ</source>
        <translation>Schritt 3: Sensoren und Messdatenerfassung</translation>
    </message>
    <message>
        <source>Sensors powered, DAQ connected</source>
        <translation>Sensoren versorgt, Messdatenerfassung verbunden</translation>
    </message>
    <message>
        <source>Relief valve 23 at 12 MPa</source>
        <translation>Druckbegrenzungsventil 23 auf 12 MPa</translation>
    </message>
    <message>
        <source>Every sensor answers (see the live view)</source>
        <translation>Jeder Sensor antwortet (siehe Live-Ansicht)</translation>
    </message>
    <message>
        <source>the experiment wizard was closed</source>
        <translation>der Versuchsassistent wurde geschlossen</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::Help</name>
    <message>
        <source>the desktop app, serial and Modbus acquisition, reports</source>
        <translation>die Desktop-Anwendung, serielle und Modbus-Messdatenerfassung, Berichte</translation>
    </message>
    <message>
        <source>the rig twin&apos;s stiff solver</source>
        <translation>der steife Löser des Prüfstandszwillings</translation>
    </message>
    <message>
        <source>networks, trainers, least squares</source>
        <translation>Netze, Trainer, kleinste Quadrate</translation>
    </message>
    <message>
        <source>the campaign store</source>
        <translation>der Kampagnenspeicher</translation>
    </message>
    <message>
        <source>rig, protocol, plan and model files</source>
        <translation>Prüfstands-, Protokoll-, Prüfplan- und Modelldateien</translation>
    </message>
    <message>
        <source>Predicts a hydraulic cylinder&apos;s displacement one horizon ahead from five rig sensors, and runs the cylinder&apos;s acceptance tests.</source>
        <translation>Sagt den Weg eines Hydraulikzylinders einen Horizont voraus aus fünf Prüfstandssensoren und führt die Abnahmeprüfungen des Zylinders durch.</translation>
    </message>
    <message>
        <source>Licence: GNU General Public License, version 3 or later (GPL-3.0-or-later).</source>
        <translation>Lizenz: GNU General Public License, Version 3 oder später (GPL-3.0-or-later).</translation>
    </message>
    <message>
        <source>Build: %1. Running on Qt %2.</source>
        <translation>Build: %1. Läuft mit Qt %2.</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <source>used for</source>
        <translation>verwendet für</translation>
    </message>
    <message>
        <source>licence</source>
        <translation>Lizenz</translation>
    </message>
    <message>
        <source>the analysis charts (zoom, pan, crosshair)</source>
        <translation>die Auswertediagramme (Zoom, Verschieben, Fadenkreuz)</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>Mausrad</translation>
    </message>
    <message>
        <source>Chart: zoom about the cursor (in Results: click the chart first, or hold Ctrl)</source>
        <translation>Diagramm: um den Mauszeiger zoomen (in Ergebnisse: erst das Diagramm anklicken oder Strg halten)</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>Ziehen mit linker Taste</translation>
    </message>
    <message>
        <source>Chart: zoom to the rectangle</source>
        <translation>Diagramm: auf das Rechteck zoomen</translation>
    </message>
    <message>
        <source>Middle drag, Ctrl+left drag, arrow keys</source>
        <translation>Ziehen mit mittlerer Taste, Strg+linke Taste, Pfeiltasten</translation>
    </message>
    <message>
        <source>Chart: pan</source>
        <translation>Diagramm: verschieben</translation>
    </message>
    <message>
        <source>Double click, Home</source>
        <translation>Doppelklick, Pos1</translation>
    </message>
    <message>
        <source>Chart: back to the whole chart</source>
        <translation>Diagramm: zurück zum ganzen Diagramm</translation>
    </message>
    <message>
        <source>Click on a legend entry</source>
        <translation>Klick auf einen Legendeneintrag</translation>
    </message>
    <message>
        <source>Chart: hide or show the series</source>
        <translation>Diagramm: Datenreihe aus- oder einblenden</translation>
    </message>
    <message>
        <source>Right click</source>
        <translation>Rechtsklick</translation>
    </message>
    <message>
        <source>Chart: copy, save as PNG or SVG</source>
        <translation>Diagramm: kopieren, als PNG oder SVG speichern</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ImportDialog</name>
    <message>
        <source>— not imported</source>
        <translation>— nicht importiert</translation>
    </message>
    <message>
        <source>time t</source>
        <translation>Zeit t</translation>
    </message>
    <message>
        <source>cap-side pressure pn</source>
        <translation>Druck kolbenseitig pn</translation>
    </message>
    <message>
        <source>rod-side pressure pr</source>
        <translation>Druck stangenseitig pr</translation>
    </message>
    <message>
        <source>inlet flow qs</source>
        <translation>Zulaufstrom qs</translation>
    </message>
    <message>
        <source>oil temperature T</source>
        <translation>Öltemperatur T</translation>
    </message>
    <message>
        <source>displacement x</source>
        <translation>Weg x</translation>
    </message>
    <message>
        <source>stroke id</source>
        <translation>Hub-Nummer</translation>
    </message>
    <message>
        <source>load set point</source>
        <translation>Sollwert Last</translation>
    </message>
    <message>
        <source>flow set point</source>
        <translation>Sollwert Volumenstrom</translation>
    </message>
    <message>
        <source>temperature set point</source>
        <translation>Sollwert Temperatur</translation>
    </message>
    <message>
        <source>stroke phase</source>
        <translation>Hubphase</translation>
    </message>
    <message>
        <source>disturbance scenario</source>
        <translation>Störszenario</translation>
    </message>
    <message>
        <source>DAQ sequence number</source>
        <translation>DAQ-Folgenummer</translation>
    </message>
    <message>
        <source>from the file / not given</source>
        <translation>aus der Datei / nicht angegeben</translation>
    </message>
    <message>
        <source>Import data</source>
        <translation>Daten importieren</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>Datei:</translation>
    </message>
    <message>
        <source>Into campaign:</source>
        <translation>In Kampagne:</translation>
    </message>
    <message>
        <source>A campaign that does not exist yet is created</source>
        <translation>Eine noch nicht vorhandene Kampagne wird angelegt</translation>
    </message>
    <message>
        <source>comma ,</source>
        <translation>Komma ,</translation>
    </message>
    <message>
        <source>semicolon ;</source>
        <translation>Semikolon ;</translation>
    </message>
    <message>
        <source>tab</source>
        <translation>Tabulator</translation>
    </message>
    <message>
        <source>point 1.5</source>
        <translation>Punkt 1.5</translation>
    </message>
    <message>
        <source>comma 1,5</source>
        <translation>Komma 1,5</translation>
    </message>
    <message>
        <source>The line the column names are on; the lines before it are skipped</source>
        <translation>Die Zeile mit den Spaltennamen; die Zeilen davor werden übersprungen</translation>
    </message>
    <message>
        <source>profile name</source>
        <translation>Profilname</translation>
    </message>
    <message>
        <source>Save profile</source>
        <translation>Profil speichern</translation>
    </message>
    <message>
        <source>Delimiter:</source>
        <translation>Trennzeichen:</translation>
    </message>
    <message>
        <source>Decimal:</source>
        <translation>Dezimalzeichen:</translation>
    </message>
    <message>
        <source>Header line:</source>
        <translation>Kopfzeile:</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>Profil:</translation>
    </message>
    <message>
        <source>Profile “%1” saved in %2</source>
        <translation>Profil „%1“ gespeichert in %2</translation>
    </message>
    <message>
        <source>First rows of the file</source>
        <translation>Erste Zeilen der Datei</translation>
    </message>
    <message>
        <source>File column</source>
        <translation>Dateispalte</translation>
    </message>
    <message>
        <source>HydroCast channel</source>
        <translation>HydroCast-Kanal</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Versatz</translation>
    </message>
    <message>
        <source>Columns: value = raw × gain + offset, in the unit chosen</source>
        <translation>Spalten: Wert = Rohwert × Verstärkung + Versatz, in der gewählten Einheit</translation>
    </message>
    <message>
        <source>from the time column</source>
        <translation>aus der Zeitspalte</translation>
    </message>
    <message>
        <source>from the sample index</source>
        <translation>aus dem Messpunktindex</translation>
    </message>
    <message>
        <source>Time:</source>
        <translation>Zeit:</translation>
    </message>
    <message>
        <source>one stroke, or by the stroke id column</source>
        <translation>ein Hub, oder nach der Spalte Hub-Nummer</translation>
    </message>
    <message>
        <source>detected from the displacement</source>
        <translation>aus dem Weg erkannt</translation>
    </message>
    <message>
        <source>Strokes:</source>
        <translation>Hübe:</translation>
    </message>
    <message>
        <source>load</source>
        <translation>Last</translation>
    </message>
    <message>
        <source>flow</source>
        <translation>Volumenstrom</translation>
    </message>
    <message>
        <source>temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <source>Set points:</source>
        <translation>Sollwerte:</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <source>Into campaign</source>
        <translation>In Kampagne</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast-Kampagnen (*.hcdb)</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>The file has the header of profile “%1”: its mapping is filled in.</source>
        <translation>Die Datei hat die Kopfzeile des Profils „%1“: seine Zuordnung ist eingetragen.</translation>
    </message>
    <message>
        <source>Guessed from the first lines: check the delimiter, decimal separator and header line, then map the columns.</source>
        <translation>Aus den ersten Zeilen geschätzt: Trennzeichen, Dezimalzeichen und Kopfzeile prüfen, dann die Spalten zuordnen.</translation>
    </message>
    <message>
        <source>Two-point…</source>
        <translation>Zwei Punkte…</translation>
    </message>
    <message>
        <source>Gain and offset from two readings: raw A is value A, raw B is value B</source>
        <translation>Verstärkung und Versatz aus zwei Ablesungen: Rohwert A ist Wert A, Rohwert B ist Wert B</translation>
    </message>
    <message>
        <source>Two-point calibration of %1</source>
        <translation>Zweipunktkalibrierung von %1</translation>
    </message>
    <message>
        <source>raw A</source>
        <translation>Rohwert A</translation>
    </message>
    <message>
        <source>value A</source>
        <translation>Wert A</translation>
    </message>
    <message>
        <source>raw B</source>
        <translation>Rohwert B</translation>
    </message>
    <message>
        <source>value B</source>
        <translation>Wert B</translation>
    </message>
    <message>
        <source>Two-point calibration: give four numbers, with two different raw values.</source>
        <translation>Zweipunktkalibrierung: vier Zahlen angeben, mit zwei verschiedenen Rohwerten.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keins)</translation>
    </message>
    <message>
        <source>Give the profile a name.</source>
        <translation>Dem Profil einen Namen geben.</translation>
    </message>
    <message>
        <source>Cannot make the folder %1</source>
        <translation>Der Ordner %1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Choose the file to import and the campaign to import into.</source>
        <translation>Die zu importierende Datei und die Zielkampagne wählen.</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Importing %1…</source>
        <translation>%1 wird importiert…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Imported %1 rows: %2 strokes, %3 samples of no stroke, into %4%5.</source>
        <translation>%1 Zeilen importiert: %2 Hübe, %3 Messpunkte ohne Hub, in %4%5.</translation>
    </message>
    <message>
        <source> (created)</source>
        <translation> (angelegt)</translation>
    </message>
    <message>
        <source>Not imported: %1.</source>
        <translation>Nicht importiert: %1.</translation>
    </message>
    <message>
        <source>Import cancelled: nothing was stored.</source>
        <translation>Import abgebrochen: nichts wurde gespeichert.</translation>
    </message>
    <message>
        <source>Nothing imported: %1</source>
        <translation>Nichts importiert: %1</translation>
    </message>
    <message>
        <source>Logs (*.csv *.txt *.tsv *.dat *.lvm);;All files (*)</source>
        <translation>Messdateien (*.csv *.txt *.tsv *.dat *.lvm);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>A LabVIEW measurement file: its header gives the delimiter, the decimal separator and the column names; later segments are read on. Map the columns.</source>
        <translation>Eine LabVIEW-Messdatei: ihr Kopf nennt Trennzeichen, Dezimalzeichen und Spaltennamen; spätere Segmente werden mitgelesen. Die Spalten zuordnen.</translation>
    </message>
    <message>
        <source>The file has no flow column: the inlet flow is stored as missing (NaN). To train on it, choose the theoretical stage-1 target (the flow from the displacement, eq. 20) and the cascade&apos;s inputs for the single network; the eq. 17 and physics-oracle baselines need the measured flow and are left out.</source>
        <translation>Die Datei hat keine Volumenstromspalte: der Zulaufstrom wird als fehlend (NaN) gespeichert. Zum Training darauf das theoretische Ziel der Stufe 1 (den Volumenstrom aus dem Weg, Gl. 20) und die Eingänge der Kaskade für das einzelne Netz wählen; die Referenzen nach Gl. 17 und das physikalische Orakel brauchen den gemessenen Volumenstrom und entfallen.</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::IoSource</name>
    <message>
        <source>Serial %1, %2 Bd</source>
        <translation>Seriell %1, %2 Bd</translation>
    </message>
    <message>
        <source>Modbus RTU %1, %2 Bd, unit %3</source>
        <translation>Modbus RTU %1, %2 Bd, Gerät %3</translation>
    </message>
    <message>
        <source>Modbus TCP %1:%2</source>
        <translation>Modbus-TCP %1:%2</translation>
    </message>
    <message>
        <source>Text stream %1, %2 Bd</source>
        <translation>Textstrom %1, %2 Bd</translation>
    </message>
    <message>
        <source>Simulated rig (%1, %2 Hz, %3x)</source>
        <translation>Simulierter Prüfstand (%1, %2 Hz, %3×)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::LiveView</name>
    <message>
        <source>pn cap-side pressure</source>
        <translation>pn Druck Kolbenseite</translation>
    </message>
    <message>
        <source>pr rod-side pressure</source>
        <translation>pr Druck Stangenseite</translation>
    </message>
    <message>
        <source>Qs inlet flow</source>
        <translation>Qs Zulaufvolumenstrom</translation>
    </message>
    <message>
        <source>T oil temperature</source>
        <translation>T Öltemperatur</translation>
    </message>
    <message>
        <source>x displacement</source>
        <translation>x Weg</translation>
    </message>
    <message>
        <source>Readings</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Cap-side pressure pn</source>
        <translation>Druck Kolbenseite pn</translation>
    </message>
    <message>
        <source>Rod-side pressure pr</source>
        <translation>Druck Stangenseite pr</translation>
    </message>
    <message>
        <source>Inlet flow Qs</source>
        <translation>Zulaufvolumenstrom Qs</translation>
    </message>
    <message>
        <source>Oil temperature T</source>
        <translation>Öltemperatur T</translation>
    </message>
    <message>
        <source>Displacement x</source>
        <translation>Weg x</translation>
    </message>
    <message>
        <source>x predicted one horizon ahead</source>
        <translation>x einen Horizont vorausgesagt</translation>
    </message>
    <message>
        <source>No model loaded</source>
        <translation>Kein Modell geladen</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>No model loaded: no prediction.</source>
        <translation>Kein Modell geladen: keine Vorhersage.</translation>
    </message>
    <message>
        <source>Prediction +%1 ms: %2; inputs inside the training envelope</source>
        <translation>Vorhersage +%1 ms: %2; Eingänge innerhalb des Trainingsbereichs</translation>
    </message>
    <message>
        <source>Prediction +%1 ms: %2; outside the training envelope: %3</source>
        <translation>Vorhersage +%1 ms: %2; außerhalb des Trainingsbereichs: %3</translation>
    </message>
    <message>
        <source>CLOSE NOW</source>
        <translation>JETZT SCHLIESSEN</translation>
    </message>
    <message>
        <source>Delay map…</source>
        <translation>Verzögerungskennfeld…</translation>
    </message>
    <message>
        <source>Load the stopping-delay map of hydrocast-cli position --json: the indicator then scales the model&apos;s predicted travel to the delay of the present pressure, flow and temperature</source>
        <translation>Das Stoppverzögerungs-Kennfeld aus hydrocast-cli position --json laden: die Anzeige skaliert dann den vorhergesagten Weg des Modells auf die Verzögerung bei aktuellem Druck, Durchfluss und aktueller Temperatur</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Close at the model&apos;s own horizon again</source>
        <translation>Wieder beim eigenen Horizont des Modells schließen</translation>
    </message>
    <message>
        <source>Stopping-delay map</source>
        <translation>Stoppverzögerungs-Kennfeld</translation>
    </message>
    <message>
        <source>Positioning results (*.json)</source>
        <translation>Positionierergebnisse (*.json)</translation>
    </message>
    <message>
        <source>%1 cannot be read</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>Stopping-delay map loaded</source>
        <translation>Stoppverzögerungs-Kennfeld geladen</translation>
    </message>
    <message>
        <source>Closing law: stopping-delay map, %1 ms now</source>
        <translation>Schließgesetz: Stoppverzögerungs-Kennfeld, jetzt %1 ms</translation>
    </message>
    <message>
        <source>Closing law: the model&apos;s horizon, %1 ms</source>
        <translation>Schließgesetz: Horizont des Modells, %1 ms</translation>
    </message>
    <message>
        <source>Scroll back over the last 10 minutes (the view pauses; End or Space: live again)</source>
        <translation>Über die letzten 10 Minuten zurückblättern (die Ansicht hält an; Ende oder Leertaste: wieder live)</translation>
    </message>
    <message>
        <source>Pause live view</source>
        <translation>Live-Ansicht anhalten</translation>
    </message>
    <message>
        <source>Mark in live view</source>
        <translation>Markierung in der Live-Ansicht</translation>
    </message>
    <message>
        <source>PAUSED (acquiring) – Space: live</source>
        <translation>ANGEHALTEN (Erfassung läuft) – Leertaste: live</translation>
    </message>
    <message>
        <source>Mark %1</source>
        <translation>Markierung %1</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::MainWindow</name>
    <message>
        <source>HydroCast</source>
        <translation>HydroCast</translation>
    </message>
    <message>
        <source>Limits OK</source>
        <translation>Grenzwerte eingehalten</translation>
    </message>
    <message>
        <source>ALARM: %1</source>
        <translation>ALARM: %1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>&amp;Campaign</source>
        <translation>&amp;Kampagne</translation>
    </message>
    <message>
        <source>&amp;New campaign…</source>
        <translation>&amp;Neue Kampagne…</translation>
    </message>
    <message>
        <source>New campaign</source>
        <translation>Neue Kampagne</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast-Kampagnen (*.hcdb)</translation>
    </message>
    <message>
        <source>&amp;Open campaign…</source>
        <translation>Kampagne ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open campaign</source>
        <translation>Kampagne öffnen</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Export data and event log…</source>
        <translation>Daten und Ereignisprotokoll &amp;exportieren…</translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation>In Ordner exportieren</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>&amp;Source</source>
        <translation>&amp;Quelle</translation>
    </message>
    <message>
        <source>Data &amp;source and settings…</source>
        <translation>Daten&amp;quelle und Einstellungen…</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Versuch</translation>
    </message>
    <message>
        <source>&amp;Experiment wizard…</source>
        <translation>Versuchs&amp;assistent…</translation>
    </message>
    <message>
        <source>&amp;Manual recording</source>
        <translation>&amp;Manuelle Aufzeichnung</translation>
    </message>
    <message>
        <source>Emergency &amp;stop</source>
        <translation>&amp;NOT-HALT</translation>
    </message>
    <message>
        <source>emergency stop key</source>
        <translation>NOT-HALT-Taste</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Hauptleiste</translation>
    </message>
    <message>
        <source>Experiment wizard</source>
        <translation>Versuchsassistent</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (F12)</source>
        <translation>NOT-HALT (F12)</translation>
    </message>
    <message>
        <source>emergency stop button</source>
        <translation>NOT-HALT-Schalter</translation>
    </message>
    <message>
        <source>Resume run</source>
        <translation>Versuchslauf fortsetzen</translation>
    </message>
    <message>
        <source>Strokes</source>
        <translation>Hübe</translation>
    </message>
    <message>
        <source>All kinds</source>
        <translation>Alle Arten</translation>
    </message>
    <message>
        <source>Filter messages…</source>
        <translation>Meldungen filtern…</translation>
    </message>
    <message>
        <source>Show:</source>
        <translation>Anzeigen:</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Ereignisprotokoll</translation>
    </message>
    <message>
        <source>No source</source>
        <translation>Keine Quelle</translation>
    </message>
    <message>
        <source>No campaign</source>
        <translation>Keine Kampagne</translation>
    </message>
    <message>
        <source>HydroCast – %1</source>
        <translation>HydroCast – %1</translation>
    </message>
    <message>
        <source>No campaign open</source>
        <translation>Keine Kampagne geöffnet</translation>
    </message>
    <message>
        <source>Campaign %1: %2 strokes stored, %3 complete, matrix of %4 conditions</source>
        <translation>Kampagne %1: %2 Hübe gespeichert, %3 vollständig, Matrix mit %4 Bedingungen</translation>
    </message>
    <message>
        <source>The run of this campaign was interrupted. It resumes at condition %1 of %2.</source>
        <translation>Der Versuchslauf dieser Kampagne wurde unterbrochen. Er wird bei Bedingung %1 von %2 fortgesetzt.</translation>
    </message>
    <message>
        <source>Cannot create %1: %2</source>
        <translation>%1 kann nicht angelegt werden: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>the data source was changed</source>
        <translation>die Datenquelle wurde gewechselt</translation>
    </message>
    <message>
        <source>link up</source>
        <translation>Verbindung hergestellt</translation>
    </message>
    <message>
        <source>link lost: %1</source>
        <translation>Verbindung verloren: %1</translation>
    </message>
    <message>
        <source>Link up – %1 frames/s, %2 gaps (%3 lost), %4 reconnects</source>
        <translation>Verbindung steht – %1 Frames/s, %2 Lücken (%3 verloren), %4 Neuverbindungen</translation>
    </message>
    <message>
        <source>LINK DOWN: %1</source>
        <translation>VERBINDUNG UNTERBROCHEN: %1</translation>
    </message>
    <message>
        <source>New campaign for the experiment</source>
        <translation>Neue Kampagne für den Versuch</translation>
    </message>
    <message>
        <source>The new language applies when HydroCast is started again.</source>
        <translation>Die neue Sprache gilt nach dem nächsten Start von HydroCast.</translation>
    </message>
    <message>
        <source>Exported %1 and its event log to %2</source>
        <translation>%1 und das Ereignisprotokoll nach %2 exportiert</translation>
    </message>
    <message>
        <source>Open or create a campaign to record.</source>
        <translation>Zum Aufzeichnen eine Kampagne öffnen oder anlegen.</translation>
    </message>
    <message>
        <source>manual recording started (stroke %1)</source>
        <translation>manuelle Aufzeichnung gestartet (Hub %1)</translation>
    </message>
    <message>
        <source>manual recording stopped: %1 samples</source>
        <translation>manuelle Aufzeichnung beendet: %1 Messwerte</translation>
    </message>
    <message>
        <source>HydroCast was closed</source>
        <translation>HydroCast wurde geschlossen</translation>
    </message>
    <message>
        <source>setpoint</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>command</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <source>confirm</source>
        <translation>Bestätigung</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <source>link</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Rig</source>
        <translation>Prüfstand</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>Training</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>Live view predicts with %1</source>
        <translation>Live-Ansicht sagt mit %1 voraus</translation>
    </message>
    <message>
        <source>Model %1 not loaded: %2</source>
        <translation>Modell %1 nicht geladen: %2</translation>
    </message>
    <message>
        <source>No port chosen for the %1 source; using the simulated rig.</source>
        <translation>Für die Quelle %1 ist keine Schnittstelle gewählt; der simulierte Prüfstand wird verwendet.</translation>
    </message>
    <message>
        <source>Stopping-delay map not loaded: %1</source>
        <translation>Stoppverzögerungs-Kennfeld nicht geladen: %1</translation>
    </message>
    <message>
        <source>&amp;Acceptance test…</source>
        <translation>&amp;Abnahmeprüfung…</translation>
    </message>
    <message>
        <source>&amp;Seal wear across campaigns…</source>
        <translation>&amp;Dichtungsverschleiß über Kampagnen…</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;Report a problem</source>
        <translation>&amp;Problem melden</translation>
    </message>
    <message>
        <source>Version, platform and the last event-log lines copied to the clipboard.</source>
        <translation>Version, Plattform und die letzten Zeilen des Ereignisprotokolls in die Zwischenablage kopiert.</translation>
    </message>
    <message>
        <source>&amp;About HydroCast</source>
        <translation>Ü&amp;ber HydroCast</translation>
    </message>
    <message>
        <source>About HydroCast</source>
        <translation>Über HydroCast</translation>
    </message>
    <message>
        <source>the acceptance test holds the port</source>
        <translation>die Abnahmeprüfung belegt die Schnittstelle</translation>
    </message>
    <message>
        <source>%1: held by the acceptance test</source>
        <translation>%1: von der Abnahmeprüfung belegt</translation>
    </message>
    <message>
        <source>acceptance test on %1</source>
        <translation>Abnahmeprüfung an %1</translation>
    </message>
    <message>
        <source>acceptance test released %1</source>
        <translation>Abnahmeprüfung hat %1 freigegeben</translation>
    </message>
    <message>
        <source>%1 at %2 s</source>
        <translation>%1 bei %2 s</translation>
    </message>
    <message>
        <source>Link up – %1 lines/s, lost lines not counted (no sequence column), %2 reconnects</source>
        <translation>Verbindung steht – %1 Zeilen/s, verlorene Zeilen nicht zählbar (keine Folgenummer-Spalte), %2 Wiederverbindungen</translation>
    </message>
    <message>
        <source>&amp;Import data…</source>
        <translation>Daten &amp;importieren…</translation>
    </message>
    <message>
        <source>%1 not started: %2</source>
        <translation>%1 nicht gestartet: %2</translation>
    </message>
    <message>
        <source>Replay of %1</source>
        <translation>Wiedergabe von %1</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::MatrixPage</name>
    <message>
        <source>Test matrix</source>
        <translation>Versuchsmatrix</translation>
    </message>
    <message>
        <source>Steps 4–10: relief valve 25 load pressures (inner loop), inlet flows, oil temperatures (outer loop). Lists and ranges start:step:end.</source>
        <translation>Schritte 4–10: Lastdrücke am Druckbegrenzungsventil 25 (innere Schleife), Zulaufvolumenströme, Öltemperaturen (äußere Schleife). Listen und Bereiche als Anfang:Schritt:Ende.</translation>
    </message>
    <message>
        <source> L/min</source>
        <translation> L/min</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Load (MPa)</source>
        <translation>Last (MPa)</translation>
    </message>
    <message>
        <source>Flow (L/min)</source>
        <translation>Volumenstrom (L/min)</translation>
    </message>
    <message>
        <source>Set on</source>
        <translation>Einstellung über</translation>
    </message>
    <message>
        <source>Oil (°C)</source>
        <translation>Öl (°C)</translation>
    </message>
    <message>
        <source>Reset to protocol defaults</source>
        <translation>Auf Protokollvorgaben zurücksetzen</translation>
    </message>
    <message>
        <source>Load pressures (MPa):</source>
        <translation>Lastdrücke (MPa):</translation>
    </message>
    <message>
        <source>Inlet flows (L/min):</source>
        <translation>Zulaufvolumenströme (L/min):</translation>
    </message>
    <message>
        <source>Valve 8 alone below:</source>
        <translation>Nur Ventil 8 unterhalb von:</translation>
    </message>
    <message>
        <source>Oil temperatures (°C):</source>
        <translation>Öltemperaturen (°C):</translation>
    </message>
    <message>
        <source>Load pressures: %1</source>
        <translation>Lastdrücke: %1</translation>
    </message>
    <message>
        <source>Inlet flows: %1</source>
        <translation>Zulaufvolumenströme: %1</translation>
    </message>
    <message>
        <source>Oil temperatures: %1</source>
        <translation>Öltemperaturen: %1</translation>
    </message>
    <message>
        <source>Load pressures must lie in 0–25 MPa and flows in 0–20 L/min.</source>
        <translation>Lastdrücke müssen zwischen 0 und 25 MPa, Volumenströme zwischen 0 und 20 L/min liegen.</translation>
    </message>
    <message>
        <source>%1 conditions (%2 loads × %3 flows × %4 temperatures)</source>
        <translation>%1 Bedingungen (%2 Lasten × %3 Volumenströme × %4 Temperaturen)</translation>
    </message>
    <message>
        <source>valve 8</source>
        <translation>Ventil 8</translation>
    </message>
    <message>
        <source>throttle 9</source>
        <translation>Drossel 9</translation>
    </message>
    <message>
        <source>No valid matrix</source>
        <translation>Keine gültige Matrix</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::PlotPanel</name>
    <message>
        <source>Device time (s)</source>
        <translation>Gerätezeit (s)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>Einheiten</translation>
    </message>
    <message>
        <source>MPa (megapascal)</source>
        <translation>MPa (Megapascal)</translation>
    </message>
    <message>
        <source>bar</source>
        <translation>bar</translation>
    </message>
    <message>
        <source>L/min (litres per minute)</source>
        <translation>L/min (Liter pro Minute)</translation>
    </message>
    <message>
        <source>mm (millimetres)</source>
        <translation>mm (Millimeter)</translation>
    </message>
    <message>
        <source>&amp;Pressure:</source>
        <translation>&amp;Druck:</translation>
    </message>
    <message>
        <source>&amp;Flow:</source>
        <translation>&amp;Volumenstrom:</translation>
    </message>
    <message>
        <source>&amp;Displacement:</source>
        <translation>&amp;Weg:</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Darstellung</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>Hell</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>Dunkel</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>&amp;Theme:</source>
        <translation>&amp;Farbschema:</translation>
    </message>
    <message>
        <source>The new language applies to every window when HydroCast is started again.</source>
        <translation>Die neue Sprache gilt für alle Fenster nach dem nächsten Start von HydroCast.</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::ResultsView</name>
    <message>
        <source>%1 rows to %2</source>
        <translation>%1 Zeilen nach %2</translation>
    </message>
    <message>
        <source>%1 (%2 pages, %3 kB)</source>
        <translation>%1 (%2 Seiten, %3 kB)</translation>
    </message>
    <message>
        <source>model file (.json)</source>
        <translation>Modelldatei (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <source>HydroCast model (*.json)</source>
        <translation>HydroCast-Modell (*.json)</translation>
    </message>
    <message>
        <source>Evaluate</source>
        <translation>Auswerten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export weights</source>
        <translation>Gewichte exportieren</translation>
    </message>
    <message>
        <source>JSON (model file)</source>
        <translation>JSON (Modelldatei)</translation>
    </message>
    <message>
        <source>CSV (weights, scalers)</source>
        <translation>CSV (Gewichte, Skalierungen)</translation>
    </message>
    <message>
        <source>C99 header and source</source>
        <translation>C99-Header und -Quelltext</translation>
    </message>
    <message>
        <source>Folder for the exported weights</source>
        <translation>Ordner für die exportierten Gewichte</translation>
    </message>
    <message>
        <source>weights</source>
        <translation>Gewichte</translation>
    </message>
    <message>
        <source>%1 files in %2</source>
        <translation>%1 Dateien in %2</translation>
    </message>
    <message>
        <source>Export data (CSV)…</source>
        <translation>Daten exportieren (CSV)…</translation>
    </message>
    <message>
        <source>Campaign data</source>
        <translation>Kampagnendaten</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <source>Export report…</source>
        <translation>Bericht exportieren…</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>Modell:</translation>
    </message>
    <message>
        <source>Choose a model and press Evaluate.</source>
        <translation>Ein Modell wählen und „Auswerten“ drücken.</translation>
    </message>
    <message>
        <source>Open a campaign and choose a model file first.</source>
        <translation>Zuerst eine Kampagne öffnen und eine Modelldatei wählen.</translation>
    </message>
    <message>
        <source>Evaluation failed: %1</source>
        <translation>Auswertung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Evaluating %1 on the test strokes of %2…</source>
        <translation>%1 wird an den Testhüben von %2 ausgewertet…</translation>
    </message>
    <message>
        <source>%1 – %2 sections, %3 tables, %4 charts (generated %5)</source>
        <translation>%1 – %2 Abschnitte, %3 Tabellen, %4 Diagramme (erstellt %5)</translation>
    </message>
    <message>
        <source>Exported %1: %2</source>
        <translation>%1 exportiert: %2</translation>
    </message>
    <message>
        <source>Export of %1 failed: %2</source>
        <translation>Export von %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>%1 wird exportiert…</translation>
    </message>
    <message>
        <source>Wait for the running job to finish.</source>
        <translation>Warten, bis der laufende Auftrag fertig ist.</translation>
    </message>
    <message>
        <source>positioning results (hydrocast-cli position --json), optional</source>
        <translation>Positionierergebnisse (hydrocast-cli position --json), optional</translation>
    </message>
    <message>
        <source>With a positioning file the stop errors of the valve-closing strategies are shown per condition.</source>
        <translation>Mit einer Positionierdatei werden die Haltefehler der Ventilschließstrategien je Bedingung angezeigt.</translation>
    </message>
    <message>
        <source>Positioning:</source>
        <translation>Positionierung:</translation>
    </message>
    <message>
        <source>Positioning results</source>
        <translation>Positionierergebnisse</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Stroke:</source>
        <translation>Hub:</translation>
    </message>
    <message>
        <source>by load</source>
        <translation>nach Last</translation>
    </message>
    <message>
        <source>by flow</source>
        <translation>nach Volumenstrom</translation>
    </message>
    <message>
        <source>by temperature</source>
        <translation>nach Temperatur</translation>
    </message>
    <message>
        <source>by scenario</source>
        <translation>nach Szenario</translation>
    </message>
    <message>
        <source>Order:</source>
        <translation>Reihenfolge:</translation>
    </message>
    <message>
        <source>stroke %1 – %2, %3, %4</source>
        <translation>Hub %1 – %2, %3, %4</translation>
    </message>
    <message>
        <source>Zoom both curves to a phase of the stroke</source>
        <translation>Beide Kurven auf eine Phase des Hubs zoomen</translation>
    </message>
    <message>
        <source>Phase:</source>
        <translation>Phase:</translation>
    </message>
    <message>
        <source>whole stroke</source>
        <translation>ganzer Hub</translation>
    </message>
    <message>
        <source>%1, %2 – %3 s</source>
        <translation>%1, %2 bis %3 s</translation>
    </message>
    <message>
        <source>start-up</source>
        <translation>Anlauf</translation>
    </message>
    <message>
        <source>steady</source>
        <translation>stationär</translation>
    </message>
    <message>
        <source>disturbed</source>
        <translation>gestört</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>unlabelled</source>
        <translation>ohne Kennzeichnung</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::RunPage</name>
    <message>
        <source>Run</source>
        <translation>Versuchslauf</translation>
    </message>
    <message>
        <source>Each condition: set, wait, extend and record, validate, retract, next.</source>
        <translation>Je Bedingung: einstellen, warten, ausfahren und aufzeichnen, prüfen, einfahren, weiter.</translation>
    </message>
    <message>
        <source>%v of %m strokes</source>
        <translation>%v von %m Hüben</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>Redo stroke</source>
        <translation>Hub wiederholen</translation>
    </message>
    <message>
        <source>Skip condition</source>
        <translation>Bedingung überspringen</translation>
    </message>
    <message>
        <source>Done – confirm</source>
        <translation>Erledigt – bestätigen</translation>
    </message>
    <message>
        <source>paused by the operator</source>
        <translation>vom Bediener angehalten</translation>
    </message>
    <message>
        <source>Condition %1 of %2: load %3 MPa, flow %4 L/min (%5), oil %6 °C</source>
        <translation>Bedingung %1 von %2: Last %3 MPa, Volumenstrom %4 L/min (%5), Öl %6 °C</translation>
    </message>
    <message>
        <source>valve 8</source>
        <translation>Ventil 8</translation>
    </message>
    <message>
        <source>throttle 9</source>
        <translation>Drossel 9</translation>
    </message>
    <message>
        <source>✔ in tolerance</source>
        <translation>✔ in der Toleranz</translation>
    </message>
    <message>
        <source>✘ out of tolerance</source>
        <translation>✘ außerhalb der Toleranz</translation>
    </message>
    <message>
        <source>Paused: %1</source>
        <translation>Angehalten: %1</translation>
    </message>
    <message>
        <source>All conditions done.</source>
        <translation>Alle Bedingungen erledigt.</translation>
    </message>
    <message>
        <source>Estimated time to the end: %1</source>
        <translation>Geschätzte Restdauer: %1</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::SafetyMonitor</name>
    <message>
        <source>pressure %1 MPa above the limit of %2 MPa</source>
        <translation>Druck %1 MPa über dem Grenzwert von %2 MPa</translation>
    </message>
    <message>
        <source>oil temperature %1 °C above the limit of %2 °C</source>
        <translation>Öltemperatur %1 °C über dem Grenzwert von %2 °C</translation>
    </message>
    <message>
        <source>pressure %1 MPa near the limit of %2 MPa</source>
        <translation>Druck %1 MPa nahe am Grenzwert von %2 MPa</translation>
    </message>
    <message>
        <source>oil temperature %1 °C near the limit of %2 °C</source>
        <translation>Öltemperatur %1 °C nahe am Grenzwert von %2 °C</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>alarm: %1</source>
        <translation>Alarm: %1</translation>
    </message>
    <message>
        <source>emergency stop: valves 7 and 17 centred, heater off (%1)</source>
        <translation>NOT-HALT: Ventile 7 und 17 in Mittelstellung, Heizung aus (%1)</translation>
    </message>
    <message>
        <source>emergency stop: centre valves 7 and 17 and switch the heater off now (%1)</source>
        <translation>NOT-HALT: Ventile 7 und 17 jetzt in Mittelstellung bringen und die Heizung ausschalten (%1)</translation>
    </message>
    <message>
        <source>emergency stop acknowledged</source>
        <translation>NOT-HALT quittiert</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::SourceDialog</name>
    <message>
        <source>Data source</source>
        <translation>Datenquelle</translation>
    </message>
    <message>
        <source>Built-in simulated rig</source>
        <translation>Eingebauter simulierter Prüfstand</translation>
    </message>
    <message>
        <source>Serial port (DAQ line protocol)</source>
        <translation>Serielle Schnittstelle (DAQ-Zeilenprotokoll)</translation>
    </message>
    <message>
        <source>Modbus RTU</source>
        <translation>Modbus RTU</translation>
    </message>
    <message>
        <source>File replay</source>
        <translation>Dateiwiedergabe</translation>
    </message>
    <message>
        <source> × real time</source>
        <translation> × Echtzeit</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Schnittstelle:</translation>
    </message>
    <message>
        <source>Baud rate:</source>
        <translation>Baudrate:</translation>
    </message>
    <message>
        <source>Unit address:</source>
        <translation>Geräteadresse:</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Campaign file to replay</source>
        <translation>Wiederzugebende Kampagnendatei</translation>
    </message>
    <message>
        <source>HydroCast campaigns (*.hcdb)</source>
        <translation>HydroCast-Kampagnen (*.hcdb)</translation>
    </message>
    <message>
        <source>Campaign file:</source>
        <translation>Kampagnendatei:</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Quelle:</translation>
    </message>
    <message>
        <source>Serial port (one line of numbers per sample)</source>
        <translation>Serielle Schnittstelle (eine Zeile Zahlen je Messpunkt)</translation>
    </message>
    <message>
        <source>the device&apos;s text profile (JSON): columns, units, delimiter</source>
        <translation>das Textprofil des Geräts (JSON): Spalten, Einheiten, Trennzeichen</translation>
    </message>
    <message>
        <source>Text profile</source>
        <translation>Textprofil</translation>
    </message>
    <message>
        <source>Text profiles (*.json)</source>
        <translation>Textprofile (*.json)</translation>
    </message>
    <message>
        <source>Profile:</source>
        <translation>Profil:</translation>
    </message>
    <message>
        <source>Modbus TCP (Ethernet I/O module)</source>
        <translation>Modbus TCP (Ethernet-E/A-Modul)</translation>
    </message>
    <message>
        <source>the map&apos;s</source>
        <translation>die der Registerkarte</translation>
    </message>
    <message>
        <source>Ethernet I/O module, 0–10 V inputs</source>
        <translation>Ethernet-E/A-Modul, Eingänge 0–10 V</translation>
    </message>
    <message>
        <source>HydroCast simulated rig (takes set points)</source>
        <translation>Simulierter HydroCast-Prüfstand (nimmt Sollwerte)</translation>
    </message>
    <message>
        <source>Generic float32 module</source>
        <translation>Allgemeines float32-Modul</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>Adresse:</translation>
    </message>
    <message>
        <source>TCP port:</source>
        <translation>TCP-Port:</translation>
    </message>
    <message>
        <source>Unit id:</source>
        <translation>Geräteadresse:</translation>
    </message>
    <message>
        <source>Register map:</source>
        <translation>Registerkarte:</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::StrokeListModel</name>
    <message>
        <source>Stroke</source>
        <translation>Hub</translation>
    </message>
    <message>
        <source>Condition</source>
        <translation>Bedingung</translation>
    </message>
    <message>
        <source>Load (MPa)</source>
        <translation>Last (MPa)</translation>
    </message>
    <message>
        <source>Flow (L/min)</source>
        <translation>Volumenstrom (L/min)</translation>
    </message>
    <message>
        <source>Oil (°C)</source>
        <translation>Öl (°C)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuell</translation>
    </message>
    <message>
        <source> (valve 8)</source>
        <translation> (Ventil 8)</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>Aufzeichnung läuft</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrainingRun</name>
    <message>
        <source>a training is running already</source>
        <translation>es läuft bereits ein Training</translation>
    </message>
    <message>
        <source>no campaign to train on: open or record one first</source>
        <translation>keine Kampagne zum Trainieren: zuerst eine öffnen oder aufzeichnen</translation>
    </message>
    <message>
        <source>no model file given</source>
        <translation>keine Modelldatei angegeben</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrainingView</name>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>Daten</translation>
    </message>
    <message>
        <source>no campaign open</source>
        <translation>keine Kampagne geöffnet</translation>
    </message>
    <message>
        <source>Campaign:</source>
        <translation>Kampagne:</translation>
    </message>
    <message>
        <source>model file (.json)</source>
        <translation>Modelldatei (.json)</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <source>HydroCast model (*.json)</source>
        <translation>HydroCast-Modell (*.json)</translation>
    </message>
    <message>
        <source>Model file:</source>
        <translation>Modelldatei:</translation>
    </message>
    <message>
        <source>Split:</source>
        <translation>Aufteilung:</translation>
    </message>
    <message>
        <source>by stroke, 6 : 2 : 2 (training : validation : test)</source>
        <translation>nach Hüben, 6 : 2 : 2 (Training : Validierung : Test)</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Horizon:</source>
        <translation>Vorhersagehorizont:</translation>
    </message>
    <message>
        <source>Node search</source>
        <translation>Neuronensuche</translation>
    </message>
    <message>
        <source>Quick: 3 node counts, 3 folds</source>
        <translation>Schnell: 3 Neuronenzahlen, 3 Folds</translation>
    </message>
    <message>
        <source>Full: every node count</source>
        <translation>Vollständig: jede Neuronenzahl</translation>
    </message>
    <message>
        <source>Search:</source>
        <translation>Suche:</translation>
    </message>
    <message>
        <source>Folds (full search):</source>
        <translation>Folds (vollständige Suche):</translation>
    </message>
    <message>
        <source>Stage 1 (flow) nodes:</source>
        <translation>Neuronen Stufe 1 (Volumenstrom):</translation>
    </message>
    <message>
        <source>Stage 2 (next state) nodes, each layer:</source>
        <translation>Neuronen Stufe 2 (nächster Zustand), je Schicht:</translation>
    </message>
    <message>
        <source>Stage 3 (displacement) nodes:</source>
        <translation>Neuronen Stufe 3 (Weg):</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Paper&apos;s rule</source>
        <translation>Regel des Artikels</translation>
    </message>
    <message>
        <source>Fewest nodes within 5 %</source>
        <translation>Wenigste Neuronen innerhalb 5 %</translation>
    </message>
    <message>
        <source>Smallest CV error; for stage 2 the fewest nodes with every output within 10 % of its best</source>
        <translation>Kleinster CV-Fehler; für Stufe 2 die wenigsten Neuronen, bei denen jeder Ausgang innerhalb 10 % seines Bestwerts liegt</translation>
    </message>
    <message>
        <source>The fewest hidden nodes whose CV RMSE is within 5 % of the best</source>
        <translation>Die wenigsten verdeckten Neuronen, deren CV-RMSE innerhalb 5 % des besten liegt</translation>
    </message>
    <message>
        <source>Pick rule:</source>
        <translation>Auswahlregel:</translation>
    </message>
    <message>
        <source>Levenberg–Marquardt</source>
        <translation>Levenberg-Marquardt</translation>
    </message>
    <message>
        <source>Paper preset (batch BP, ω(t))</source>
        <translation>Vorgabe des Artikels (Batch-BP, ω(t))</translation>
    </message>
    <message>
        <source>MATLAB trainlm semantics, early stopping on the validation strokes</source>
        <translation>Verhalten wie MATLAB trainlm, frühes Stoppen an den Validierungshüben</translation>
    </message>
    <message>
        <source>Batch backpropagation, learning rate 0.03, at most 2000 iterations, the adaptive decreasing weight ω(t)</source>
        <translation>Batch-Backpropagation, Lernrate 0,03, höchstens 2000 Iterationen, adaptiv abnehmendes Gewicht ω(t)</translation>
    </message>
    <message>
        <source>Trainer:</source>
        <translation>Trainingsverfahren:</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Trainieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Ready.</source>
        <translation>Bereit.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <source>%1 – %2 % – about %3 left</source>
        <translation>%1 – %2 % – noch etwa %3</translation>
    </message>
    <message>
        <source>paper&apos;s rule</source>
        <translation>Regel des Artikels</translation>
    </message>
    <message>
        <source>fewest nodes</source>
        <translation>wenigste Neuronen</translation>
    </message>
    <message>
        <source>the paper reports</source>
        <translation>laut Artikel</translation>
    </message>
    <message>
        <source>Stage %1</source>
        <translation>Stufe %1</translation>
    </message>
    <message>
        <source>Model written to %1 in %2.</source>
        <translation>Modell in %2 nach %1 geschrieben.</translation>
    </message>
    <message>
        <source>Training failed: %1</source>
        <translation>Training fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Training cancelled; no model was written.</source>
        <translation>Training abgebrochen; es wurde kein Modell geschrieben.</translation>
    </message>
    <message>
        <source>Loading the campaign…</source>
        <translation>Kampagne wird geladen…</translation>
    </message>
    <message>
        <source>CV error over hidden nodes (paper Figs. 8, 9, 13)</source>
        <translation>CV-Fehler über verdeckte Neuronen (Artikel, Abb. 8, 9, 13)</translation>
    </message>
    <message>
        <source>stage 1 (flow)</source>
        <translation>Stufe 1 (Volumenstrom)</translation>
    </message>
    <message>
        <source>stage 3 (displacement)</source>
        <translation>Stufe 3 (Weg)</translation>
    </message>
    <message>
        <source>single BP, one layer</source>
        <translation>einfaches BP-Netz, eine Schicht</translation>
    </message>
    <message>
        <source>Inputs and targets</source>
        <translation>Eingänge und Ziele</translation>
    </message>
    <message>
        <source>two-point (paper)</source>
        <translation>Zweipunkt (Artikel)</translation>
    </message>
    <message>
        <source> samples</source>
        <translation> Abtastwerte</translation>
    </message>
    <message>
        <source>The displacement change dx from the least-squares slope over the last N samples, as the kinematic baseline fits it; the paper uses the two-point change over the window</source>
        <translation>Die Wegänderung dx aus der Ausgleichsgeraden über die letzten N Abtastwerte, wie die kinematische Basislinie sie anpasst; der Artikel nimmt die Zweipunkt-Änderung über das Fenster</translation>
    </message>
    <message>
        <source>Displacement history:</source>
        <translation>Weg-Vorgeschichte:</translation>
    </message>
    <message>
        <source>Stage 2 learns:</source>
        <translation>Stufe 2 lernt:</translation>
    </message>
    <message>
        <source>each state&apos;s change over the horizon</source>
        <translation>die Änderung jedes Zustands über den Horizont</translation>
    </message>
    <message>
        <source>the next state itself (version 1)</source>
        <translation>den nächsten Zustand selbst (Version 1)</translation>
    </message>
    <message>
        <source>Stage 2 loss:</source>
        <translation>Verlust der Stufe 2:</translation>
    </message>
    <message>
        <source>each output weighed by its noise</source>
        <translation>jeder Ausgang nach seinem Rauschen gewichtet</translation>
    </message>
    <message>
        <source>every output alike (version 1)</source>
        <translation>alle Ausgänge gleich (Version 1)</translation>
    </message>
    <message>
        <source>Single BP inputs:</source>
        <translation>Eingänge des Einzelnetzes:</translation>
    </message>
    <message>
        <source>the paper&apos;s (with the measured flow)</source>
        <translation>die des Artikels (mit dem gemessenen Volumenstrom)</translation>
    </message>
    <message>
        <source>the cascade&apos;s (without the measured flow)</source>
        <translation>die der Kaskade (ohne den gemessenen Volumenstrom)</translation>
    </message>
    <message>
        <source>Single BP and stage 3 learn:</source>
        <translation>Einzelnetz und Stufe 3 lernen:</translation>
    </message>
    <message>
        <source>the change x1 − x0 (paper)</source>
        <translation>die Änderung x1 − x0 (Artikel)</translation>
    </message>
    <message>
        <source>x1 over the kinematic extrapolation</source>
        <translation>x1 gegenüber der kinematischen Extrapolation</translation>
    </message>
    <message>
        <source>Stage 1 learns:</source>
        <translation>Stufe 1 lernt:</translation>
    </message>
    <message>
        <source>the measured flow, shifted by the sensor&apos;s lag</source>
        <translation>den gemessenen Volumenstrom, um die Sensorverzögerung verschoben</translation>
    </message>
    <message>
        <source>the measured flow at t0</source>
        <translation>den gemessenen Volumenstrom zu t0</translation>
    </message>
    <message>
        <source>the flow from the displacement (eq. 20; no flow meter needed)</source>
        <translation>den Volumenstrom aus dem Weg (Gl. 20; ohne Durchflussmesser)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::TrendDialog</name>
    <message>
        <source>Seal wear</source>
        <translation>Dichtungsverschleiß</translation>
    </message>
    <message>
        <source>Add campaigns…</source>
        <translation>Kampagnen hinzufügen…</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <source>Warn at a change above</source>
        <translation>Warnen bei einer Änderung über</translation>
    </message>
    <message>
        <source>Add the campaigns of one cylinder (acceptance runs or prediction campaigns).</source>
        <translation>Die Kampagnen eines Zylinders hinzufügen (Abnahmeprüfungen oder Vorhersagekampagnen).</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Campaign</source>
        <translation>Kampagne</translation>
    </message>
    <message>
        <source>Internal leakage [mL/min]</source>
        <translation>Innere Leckage [mL/min]</translation>
    </message>
    <message>
        <source>Starting pressure, extending [MPa]</source>
        <translation>Anlaufdruck, Ausfahren [MPa]</translation>
    </message>
    <message>
        <source>Starting pressure, retracting [MPa]</source>
        <translation>Anlaufdruck, Einfahren [MPa]</translation>
    </message>
    <message>
        <source>eq. 17 K1 [m³/(s·Pa)]</source>
        <translation>Gl. 17 K1 [m³/(s·Pa)]</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>Campaigns of one cylinder</source>
        <translation>Kampagnen eines Zylinders</translation>
    </message>
    <message>
        <source>Campaigns (*.hcdb)</source>
        <translation>Kampagnen (*.hcdb)</translation>
    </message>
    <message>
        <source>Reading %1 campaigns…</source>
        <translation>%1 Kampagnen werden gelesen…</translation>
    </message>
    <message>
        <source>Internal leakage over time</source>
        <translation>Innere Leckage über der Zeit</translation>
    </message>
    <message>
        <source>days after the first test</source>
        <translation>Tage nach der ersten Prüfung</translation>
    </message>
    <message>
        <source>internal leakage</source>
        <translation>innere Leckage</translation>
    </message>
    <message>
        <source>acceptance run</source>
        <translation>Abnahmeprüfung</translation>
    </message>
    <message>
        <source>eq. 17 K1 × 10 MPa (ordinary strokes)</source>
        <translation>Gl. 17 K1 × 10 MPa (gewöhnliche Hübe)</translation>
    </message>
    <message>
        <source>No campaign with a cylinder serial number.</source>
        <translation>Keine Kampagne mit einer Zylinder-Seriennummer.</translation>
    </message>
    <message>
        <source>Cylinder %1: %2 campaigns</source>
        <translation>Zylinder %1: %2 Kampagnen</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::Units</name>
    <message>
        <source>missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <source>Pressure (%1)</source>
        <translation>Druck (%1)</translation>
    </message>
    <message>
        <source>Flow (%1)</source>
        <translation>Volumenstrom (%1)</translation>
    </message>
    <message>
        <source>Temperature (%1)</source>
        <translation>Temperatur (%1)</translation>
    </message>
    <message>
        <source>Displacement (%1)</source>
        <translation>Weg (%1)</translation>
    </message>
</context>
<context>
    <name>hydrocast::ui::UserGuideDialog</name>
    <message>
        <source>HydroCast user guide</source>
        <translation>HydroCast-Benutzerhandbuch</translation>
    </message>
    <message>
        <source>The user guide is not built into this copy of HydroCast.</source>
        <translation>Das Benutzerhandbuch ist in diese HydroCast-Version nicht eingebaut.</translation>
    </message>
</context>
</TS>
