<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
    <context>
        <name>hc::app::Snapshot</name>
        <message>
            <source>cannot create the folder %1</source>
            <translation>der Ordner %1 kann nicht angelegt werden</translation>
        </message>
        <message>
            <source>cannot create a temporary folder</source>
            <translation>es kann kein temporärer Ordner angelegt werden</translation>
        </message>
        <message>
            <source>A. Technician</source>
            <translation>M. Mustermann</translation>
        </message>
        <message>
            <source>wizard page %1 did not complete</source>
            <translation>Assistentenseite %1 wurde nicht abgeschlossen</translation>
        </message>
        <message>
            <source>wizard stopped at page %1</source>
            <translation>der Assistent blieb auf Seite %1 stehen</translation>
        </message>
        <message>
            <source>the wizard did not save</source>
            <translation>der Assistent hat nicht gespeichert</translation>
        </message>
        <message>
            <source>Before</source>
            <translation>Vorher</translation>
        </message>
        <message>
            <source>After</source>
            <translation>Nachher</translation>
        </message>
        <message>
            <source>no before/after circular tests to show</source>
            <translation>keine Kreisformtests vorher/nachher zum Anzeigen</translation>
        </message>
        <message>
            <source>cannot encode %1 as PNG</source>
            <translation>%1 kann nicht als PNG kodiert werden</translation>
        </message>
        <message>
            <source>cannot write the simulated recordings</source>
            <translation>die simulierten Aufzeichnungen können nicht geschrieben werden</translation>
        </message>
        <message>
            <source>the acquire page has no "Measure on the machine"</source>
            <translation>die Erfassungsseite hat kein „An der Maschine messen“</translation>
        </message>
        <message>
            <source>the measurement program was not exported</source>
            <translation>das Messprogramm wurde nicht exportiert</translation>
        </message>
        <message>
            <source>the simulated recordings were not loaded</source>
            <translation>die simulierten Aufzeichnungen wurden nicht geladen</translation>
        </message>
        <message>
            <source>the machine history did not load</source>
            <translation>die Maschinenhistorie wurde nicht geladen</translation>
        </message>
        <message>
            <source>the task plan did not complete</source>
            <translation>der Aufgabenplan wurde nicht fertig</translation>
        </message>
        <message>
            <source>the circular tests page did not show the tests</source>
            <translation>die Seite der Kreisformtests zeigte die Tests nicht</translation>
        </message>
        <message>
            <source>the report pages need pdftoppm (poppler-utils)</source>
            <translation>die Berichtsseiten brauchen pdftoppm (poppler-utils)</translation>
        </message>
        <message>
            <source>pdftoppm failed: %1</source>
            <translation>pdftoppm ist fehlgeschlagen: %1</translation>
        </message>
        <message>
            <source>the report has %1 pages, %2 were rendered</source>
            <translation>der Bericht hat %1 Seiten, %2 wurden gerendert</translation>
        </message>
        <message>
            <source>cannot read %1</source>
            <translation>%1 ist nicht lesbar</translation>
        </message>
        <message>
            <source>no stored calibration to report</source>
            <translation>keine gespeicherte Kalibrierung für den Bericht</translation>
        </message>
        <message>
            <source>the plan on several bars did not complete</source>
            <translation>der Plan über mehrere Stäbe wurde nicht fertig</translation>
        </message>
    </context>
    <context>
        <name>hc::core</name>
        <message>
            <source>there is no plan to simulate</source>
            <translation>es gibt keinen Messplan zum Simulieren</translation>
        </message>
        <message>
            <source>the simulation failed: %1</source>
            <translation>die Simulation ist fehlgeschlagen: %1</translation>
        </message>
        <message>
            <source>the import was canceled; nothing was stored</source>
            <translation>der Import wurde abgebrochen; es wurde nichts gespeichert</translation>
        </message>
        <message>
            <source>reading %1</source>
            <translation>%1 wird gelesen</translation>
        </message>
        <message>
            <source>storing %1</source>
            <translation>%1 wird gespeichert</translation>
        </message>
        <message>
            <source>canceled</source>
            <translation>abgebrochen</translation>
        </message>
        <message>
            <source>canceled; nothing was stored</source>
            <translation>abgebrochen; es wurde nichts gespeichert</translation>
        </message>
        <message>
            <source>circular test before compensation</source>
            <translation>Kreisformtest vor der Kompensation</translation>
        </message>
        <message>
            <source>circular test before compensation: %1</source>
            <translation>Kreisformtest vor der Kompensation: %1</translation>
        </message>
        <message>
            <source>circular test after compensation</source>
            <translation>Kreisformtest nach der Kompensation</translation>
        </message>
        <message>
            <source>circular test after compensation: %1</source>
            <translation>Kreisformtest nach der Kompensation: %1</translation>
        </message>
        <message>
            <source>the work stopped unexpectedly: %1</source>
            <translation>die Verarbeitung brach unerwartet ab: %1</translation>
        </message>
        <message>
            <source>the work stopped unexpectedly</source>
            <translation>die Verarbeitung brach unerwartet ab</translation>
        </message>
        <message>
            <source>the work returned nothing</source>
            <translation>die Verarbeitung lieferte kein Ergebnis</translation>
        </message>
        <message>
            <source>the compensation was canceled; no program was written</source>
            <translation>die Kompensation wurde abgebrochen; es wurde kein Programm geschrieben</translation>
        </message>
        <message>
            <source>compensating %1</source>
            <translation>%1 wird kompensiert</translation>
        </message>
        <message>
            <source>compensated %1</source>
            <translation>%1 kompensiert</translation>
        </message>
        <message>
            <source>there is no plan to export</source>
            <translation>es gibt keinen Plan zum Exportieren</translation>
        </message>
        <message>
            <source>the profile's program settings are not usable: %1</source>
            <translation>die Programmeinstellungen des Profils sind nicht verwendbar: %1</translation>
        </message>
        <message>
            <source>building the program</source>
            <translation>das Programm wird erstellt</translation>
        </message>
        <message>
            <source>the program cannot be built: %1</source>
            <translation>das Programm kann nicht erstellt werden: %1</translation>
        </message>
        <message>
            <source>cancelled; nothing was written</source>
            <translation>abgebrochen; es wurde nichts geschrieben</translation>
        </message>
        <message>
            <source>writing %1</source>
            <translation>%1 wird geschrieben</translation>
        </message>
        <message>
            <source>the program and the pose sheet name the same file</source>
            <translation>Programm und Posenliste nennen dieselbe Datei</translation>
        </message>
        <message>
            <source>reading %1 and %2</source>
            <translation>%1 und %2 werden gelesen</translation>
        </message>
        <message>
            <source>cancelled; nothing was assembled</source>
            <translation>abgebrochen; es wurde nichts zusammengestellt</translation>
        </message>
        <message>
            <source>the dwells and the assembled measurements do not correspond</source>
            <translation>die Verweilzeiten und die zusammengestellten Messungen passen nicht zueinander</translation>
        </message>
        <message>
            <source>unknown calibration id %1</source>
            <translation>unbekannte Kalibrierungs-Id %1</translation>
        </message>
        <message>
            <source>calibrations %1 and %2 are of machines with different nominal geometry (%3, %4): their predictions cannot be compared</source>
            <translation>die Kalibrierungen %1 und %2 gehören zu Maschinen mit unterschiedlicher Nenngeometrie (%3, %4): ihre Vorhersagen sind nicht vergleichbar</translation>
        </message>
        <message>
            <source>reading the calibrations</source>
            <translation>Kalibrierungen werden gelesen</translation>
        </message>
        <message>
            <source>comparing the predictions</source>
            <translation>Vorhersagen werden verglichen</translation>
        </message>
        <message>
            <source>reading the machine's history</source>
            <translation>Historie der Maschine wird gelesen</translation>
        </message>
        <message>
            <source>The after-test “%1” cannot be analysed, so it is not linked to calibration %2: %3</source>
            <translation>Der Test nach der Kompensation „%1“ lässt sich nicht auswerten und wird daher nicht mit Kalibrierung %2 verknüpft: %3</translation>
        </message>
        <message>
            <source>canceled; nothing was linked</source>
            <translation>abgebrochen; es wurde nichts verknüpft</translation>
        </message>
        <message>
            <source>The after-test “%1” was not linked to calibration %2: %3</source>
            <translation>Der Test nach der Kompensation „%1“ wurde nicht mit Kalibrierung %2 verknüpft: %3</translation>
        </message>
        <message>
            <source>linking the circular test after compensation</source>
            <translation>der Kreisformtest nach der Kompensation wird verknüpft</translation>
        </message>
        <message>
            <source>predicting the accuracy after calibration</source>
            <translation>die Genauigkeit nach der Kalibrierung wird vorhergesagt</translation>
        </message>
        <message>
            <source>the prediction failed: %1</source>
            <translation>die Vorhersage ist fehlgeschlagen: %1</translation>
        </message>
    </context>
    <context>
        <name>hc::model::ErrorParameters</name>
        <message>
            <source>tilt of joint 1 (θ1) axis towards y</source>
            <translation>Neigung der Achse von Gelenk 1 (θ1) zur y-Achse hin</translation>
        </message>
        <message>
            <source>tilt of joint 1 (θ1) axis towards z</source>
            <translation>Neigung der Achse von Gelenk 1 (θ1) zur z-Achse hin</translation>
        </message>
        <message>
            <source>joint 1 axis location error along y</source>
            <translation>Lagefehler der Achse von Gelenk 1 in y-Richtung</translation>
        </message>
        <message>
            <source>joint 1 axis location error along z</source>
            <translation>Lagefehler der Achse von Gelenk 1 in z-Richtung</translation>
        </message>
        <message>
            <source>joint 1 encoder zero offset</source>
            <translation>Nullpunktversatz des Gebers von Gelenk 1</translation>
        </message>
        <message>
            <source>tilt of joint 2 (θ2) axis towards x</source>
            <translation>Neigung der Achse von Gelenk 2 (θ2) zur x-Achse hin</translation>
        </message>
        <message>
            <source>tilt of joint 2 (θ2) axis towards z</source>
            <translation>Neigung der Achse von Gelenk 2 (θ2) zur z-Achse hin</translation>
        </message>
        <message>
            <source>joint 2 axis location error along x</source>
            <translation>Lagefehler der Achse von Gelenk 2 in x-Richtung</translation>
        </message>
        <message>
            <source>joint 2 axis location error along z</source>
            <translation>Lagefehler der Achse von Gelenk 2 in z-Richtung</translation>
        </message>
        <message>
            <source>joint 2 encoder zero offset</source>
            <translation>Nullpunktversatz des Gebers von Gelenk 2</translation>
        </message>
        <message>
            <source>tilt of the central prismatic axis (t3) towards x</source>
            <translation>Neigung der zentralen Schubachse (t3) zur x-Achse hin</translation>
        </message>
        <message>
            <source>tilt of the central prismatic axis (t3) towards y</source>
            <translation>Neigung der zentralen Schubachse (t3) zur y-Achse hin</translation>
        </message>
        <message>
            <source>central linear encoder zero offset</source>
            <translation>Nullpunktversatz des zentralen Längengebers</translation>
        </message>
        <message>
            <source>tilt of joint 4 (θ4) axis towards x</source>
            <translation>Neigung der Achse von Gelenk 4 (θ4) zur x-Achse hin</translation>
        </message>
        <message>
            <source>tilt of joint 4 (θ4) axis towards y</source>
            <translation>Neigung der Achse von Gelenk 4 (θ4) zur y-Achse hin</translation>
        </message>
        <message>
            <source>joint 4 axis location error along x</source>
            <translation>Lagefehler der Achse von Gelenk 4 in x-Richtung</translation>
        </message>
        <message>
            <source>joint 4 axis location error along y</source>
            <translation>Lagefehler der Achse von Gelenk 4 in y-Richtung</translation>
        </message>
        <message>
            <source>joint 4 encoder zero offset</source>
            <translation>Nullpunktversatz des Gebers von Gelenk 4</translation>
        </message>
        <message>
            <source>tilt of joint 5 (θ5) axis towards x</source>
            <translation>Neigung der Achse von Gelenk 5 (θ5) zur x-Achse hin</translation>
        </message>
        <message>
            <source>tilt of joint 5 (θ5) axis towards z</source>
            <translation>Neigung der Achse von Gelenk 5 (θ5) zur z-Achse hin</translation>
        </message>
        <message>
            <source>joint 5 axis location error along x</source>
            <translation>Lagefehler der Achse von Gelenk 5 in x-Richtung</translation>
        </message>
        <message>
            <source>joint 5 axis location error along z</source>
            <translation>Lagefehler der Achse von Gelenk 5 in z-Richtung</translation>
        </message>
        <message>
            <source>joint 5 encoder zero offset</source>
            <translation>Nullpunktversatz des Gebers von Gelenk 5</translation>
        </message>
        <message>
            <source>ball-bar centre offset along x</source>
            <translation>Versatz des Kugelstab-Mittelpunkts in x-Richtung</translation>
        </message>
        <message>
            <source>ball-bar centre offset along y</source>
            <translation>Versatz des Kugelstab-Mittelpunkts in y-Richtung</translation>
        </message>
        <message>
            <source>ball-bar centre offset along z</source>
            <translation>Versatz des Kugelstab-Mittelpunkts in z-Richtung</translation>
        </message>
        <message>
            <source>leg 1 base joint location error along x</source>
            <translation>Lagefehler des Gestellgelenks von Bein 1 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 1 base joint location error along y</source>
            <translation>Lagefehler des Gestellgelenks von Bein 1 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 1 base joint location error along z</source>
            <translation>Lagefehler des Gestellgelenks von Bein 1 in z-Richtung</translation>
        </message>
        <message>
            <source>leg 1 platform joint location error along x</source>
            <translation>Lagefehler des Plattformgelenks von Bein 1 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 1 platform joint location error along y</source>
            <translation>Lagefehler des Plattformgelenks von Bein 1 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 1 platform joint location error along z</source>
            <translation>Lagefehler des Plattformgelenks von Bein 1 in z-Richtung</translation>
        </message>
        <message>
            <source>leg 2 base joint location error along x</source>
            <translation>Lagefehler des Gestellgelenks von Bein 2 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 2 base joint location error along y</source>
            <translation>Lagefehler des Gestellgelenks von Bein 2 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 2 base joint location error along z</source>
            <translation>Lagefehler des Gestellgelenks von Bein 2 in z-Richtung</translation>
        </message>
        <message>
            <source>leg 2 platform joint location error along x</source>
            <translation>Lagefehler des Plattformgelenks von Bein 2 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 2 platform joint location error along y</source>
            <translation>Lagefehler des Plattformgelenks von Bein 2 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 2 platform joint location error along z</source>
            <translation>Lagefehler des Plattformgelenks von Bein 2 in z-Richtung</translation>
        </message>
        <message>
            <source>leg 3 base joint location error along x</source>
            <translation>Lagefehler des Gestellgelenks von Bein 3 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 3 base joint location error along y</source>
            <translation>Lagefehler des Gestellgelenks von Bein 3 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 3 base joint location error along z</source>
            <translation>Lagefehler des Gestellgelenks von Bein 3 in z-Richtung</translation>
        </message>
        <message>
            <source>leg 3 platform joint location error along x</source>
            <translation>Lagefehler des Plattformgelenks von Bein 3 in x-Richtung</translation>
        </message>
        <message>
            <source>leg 3 platform joint location error along y</source>
            <translation>Lagefehler des Plattformgelenks von Bein 3 in y-Richtung</translation>
        </message>
        <message>
            <source>leg 3 platform joint location error along z</source>
            <translation>Lagefehler des Plattformgelenks von Bein 3 in z-Richtung</translation>
        </message>
        <message>
            <source>actuator 1 length offset</source>
            <translation>Längenversatz von Antrieb 1</translation>
        </message>
        <message>
            <source>actuator 2 length offset</source>
            <translation>Längenversatz von Antrieb 2</translation>
        </message>
        <message>
            <source>actuator 3 length offset</source>
            <translation>Längenversatz von Antrieb 3</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::AcquirePage</name>
        <message>
            <source>Acquire measurements</source>
            <translation>Messungen erfassen</translation>
        </message>
        <message>
            <source>#</source>
            <translation>#</translation>
        </message>
        <message>
            <source>θ1 (°)</source>
            <translation>θ1 (°)</translation>
        </message>
        <message>
            <source>θ2 (°)</source>
            <translation>θ2 (°)</translation>
        </message>
        <message>
            <source>t3 (mm)</source>
            <translation>t3 (mm)</translation>
        </message>
        <message>
            <source>θ4 (°)</source>
            <translation>θ4 (°)</translation>
        </message>
        <message>
            <source>θ5 (°)</source>
            <translation>θ5 (°)</translation>
        </message>
        <message>
            <source>d1 (mm)</source>
            <translation>d1 (mm)</translation>
        </message>
        <message>
            <source>d2 (mm)</source>
            <translation>d2 (mm)</translation>
        </message>
        <message>
            <source>d3 (mm)</source>
            <translation>d3 (mm)</translation>
        </message>
        <message>
            <source>Length (mm)</source>
            <translation>Länge (mm)</translation>
        </message>
        <message>
            <source>&amp;Import a session file</source>
            <translation>Sitzungsdatei &amp;importieren</translation>
        </message>
        <message>
            <source>&amp;Simulate on a virtual prototype</source>
            <translation>An virtuellem Prototyp &amp;simulieren</translation>
        </message>
        <message>
            <source>session.csv</source>
            <translation>session.csv</translation>
        </message>
        <message>
            <source>Browse…</source>
            <translation>Durchsuchen…</translation>
        </message>
        <message>
            <source>Paper's assumed errors (Table 4)</source>
            <translation>Angenommene Fehler der Veröffentlichung (Tabelle 4)</translation>
        </message>
        <message>
            <source>Random errors (±25″, ±25 µm)</source>
            <translation>Zufällige Fehler (±25″, ±25 µm)</translation>
        </message>
        <message>
            <source>No errors (nominal machine)</source>
            <translation>Keine Fehler (nominelle Maschine)</translation>
        </message>
        <message>
            <source> µm</source>
            <translation> µm</translation>
        </message>
        <message>
            <source>&amp;Acquire</source>
            <translation>&amp;Erfassen</translation>
        </message>
        <message>
            <source>Seed:</source>
            <translation>Startwert:</translation>
        </message>
        <message>
            <source>Noise ±:</source>
            <translation>Rauschen ±:</translation>
        </message>
        <message>
            <source>Import measurement session</source>
            <translation>Messsitzung importieren</translation>
        </message>
        <message>
            <source>Session files (*.csv)</source>
            <translation>Sitzungsdateien (*.csv)</translation>
        </message>
        <message>
            <source>Go back and compute a plan first.</source>
            <translation>Gehen Sie zurück und berechnen Sie zuerst einen Messplan.</translation>
        </message>
        <message>
            <source>The file was refused, nothing was imported: %1</source>
            <translation>Die Datei wurde abgelehnt, es wurde nichts importiert: %1</translation>
        </message>
        <message>
            <source>Simulation failed: %1</source>
            <translation>Simulation fehlgeschlagen: %1</translation>
        </message>
        <message>
            <source>Reading %1…</source>
            <translation>%1 wird gelesen…</translation>
        </message>
        <message>
            <source>Simulating the session…</source>
            <translation>Sitzung wird simuliert…</translation>
        </message>
        <message>
            <source>%1 poses read, but the session cannot be identified: %2</source>
            <translation>%1 Posen gelesen, aber die Sitzung kann nicht identifiziert werden: %2</translation>
        </message>
        <message>
            <source>%1 poses ready (%2).</source>
            <translation>%1 Posen bereit (%2).</translation>
        </message>
        <message>
            <source>simulated, seed %1</source>
            <translation>simuliert, Startwert %1</translation>
        </message>
        <message>
            <source>imported from %1</source>
            <translation>importiert aus %1</translation>
        </message>
        <message>
            <source>Import a session file, simulate one on a virtual prototype, or measure on the machine.</source>
            <translation>Importieren Sie eine Sitzungsdatei, simulieren Sie eine an einem virtuellen Prototyp, oder messen Sie an der Maschine.</translation>
        </message>
        <message>
            <source>&amp;Measure on the machine</source>
            <translation>An der &amp;Maschine messen</translation>
        </message>
        <message>
            <source>Recordings</source>
            <translation>Aufzeichnungen</translation>
        </message>
        <message>
            <source>Manual entry</source>
            <translation>Manuelle Eingabe</translation>
        </message>
        <message>
            <source>%1 poses taken, but the session cannot be identified: %2</source>
            <translation>%1 Posen übernommen, aber die Sitzung lässt sich nicht identifizieren: %2</translation>
        </message>
        <message>
            <source>%1 poses ready (measured on the machine: %2; %3 excluded).</source>
            <translation>%1 Posen bereit (an der Maschine gemessen: %2; %3 ausgeschlossen).</translation>
        </message>
        <message>
            <source>measured on the machine: %1</source>
            <translation>auf der Maschine gemessen: %1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CalibrationReport</name>
        <message>
            <source>not solved</source>
            <translation>nicht gelöst</translation>
        </message>
        <message>
            <source>not recorded</source>
            <translation>nicht erfasst</translation>
        </message>
        <message>
            <source>simulated on the virtual prototype (seed %1)</source>
            <translation>am virtuellen Prototyp simuliert (Startwert %1)</translation>
        </message>
        <message>
            <source>imported</source>
            <translation>importiert</translation>
        </message>
        <message>
            <source>imported from %1</source>
            <translation>importiert aus %1</translation>
        </message>
        <message>
            <source>imported with the session (not planned here)</source>
            <translation>mit der Sitzung importiert (nicht hier geplant)</translation>
        </message>
        <message>
            <source>optimal plan</source>
            <translation>optimaler Plan</translation>
        </message>
        <message>
            <source>the paper's plan</source>
            <translation>Plan der Veröffentlichung</translation>
        </message>
        <message>
            <source>%1: %2 poses, bar %3 mm, tool tilt up to %4°</source>
            <translation>%1: %2 Posen, Stab %3 mm, Werkzeugneigung bis %4°</translation>
        </message>
        <message>
            <source>Machine, operator and conditions</source>
            <translation>Maschine, Bediener und Bedingungen</translation>
        </message>
        <message>
            <source>Machine (profile)</source>
            <translation>Maschine (Profil)</translation>
        </message>
        <message>
            <source>Operator</source>
            <translation>Bediener</translation>
        </message>
        <message>
            <source>Measured</source>
            <translation>Gemessen</translation>
        </message>
        <message>
            <source>Calibrated</source>
            <translation>Kalibriert</translation>
        </message>
        <message>
            <source>%1, HybridCal %2</source>
            <translation>%1, HybridCal %2</translation>
        </message>
        <message>
            <source>Air temperature</source>
            <translation>Lufttemperatur</translation>
        </message>
        <message>
            <source>%1 °C</source>
            <translation>%1 °C</translation>
        </message>
        <message>
            <source>Instrument</source>
            <translation>Messgerät</translation>
        </message>
        <message>
            <source>%1, accuracy ±%2 µm (bars %3 mm)</source>
            <translation>%1, Genauigkeit ±%2 µm (Stäbe %3 mm)</translation>
        </message>
        <message>
            <source>Calibrated bar length</source>
            <translation>Kalibrierte Stablänge</translation>
        </message>
        <message>
            <source>Session</source>
            <translation>Sitzung</translation>
        </message>
        <message>
            <source>session %1, %2</source>
            <translation>Sitzung %1, %2</translation>
        </message>
        <message>
            <source>Set-up</source>
            <translation>Aufbau</translation>
        </message>
        <message>
            <source>Ball-bar centre</source>
            <translation>Kugelstab-Mittelpunkt</translation>
        </message>
        <message>
            <source>(%1, %2, %3) mm</source>
            <translation>(%1, %2, %3) mm</translation>
        </message>
        <message>
            <source>Plan</source>
            <translation>Messplan</translation>
        </message>
        <message>
            <source>Poses</source>
            <translation>Posen</translation>
        </message>
        <message>
            <source>%1 measured, %2 left out of the fit</source>
            <translation>%1 gemessen, %2 von der Anpassung ausgelassen</translation>
        </message>
        <message>
            <source>%1 measured, all fitted</source>
            <translation>%1 gemessen, alle angepasst</translation>
        </message>
        <message>
            <source>Predicted accuracy</source>
            <translation>Vorhergesagte Genauigkeit</translation>
        </message>
        <message>
            <source>G after calibration ≤ %1 µm (95 %)</source>
            <translation>G nach der Kalibrierung ≤ %1 µm (95 %)</translation>
        </message>
        <message>
            <source>Identification</source>
            <translation>Identifikation</translation>
        </message>
        <message>
            <source>Stage</source>
            <translation>Stufe</translation>
        </message>
        <message>
            <source>Parameters</source>
            <translation>Parameter</translation>
        </message>
        <message>
            <source>Measurements</source>
            <translation>Messungen</translation>
        </message>
        <message>
            <source>Iterations</source>
            <translation>Iterationen</translation>
        </message>
        <message>
            <source>Solver</source>
            <translation>Löser</translation>
        </message>
        <message>
            <source>1: serial chain and centre</source>
            <translation>1: serielle Kette und Mittelpunkt</translation>
        </message>
        <message>
            <source>2: parallel legs</source>
            <translation>2: parallele Beine</translation>
        </message>
        <message>
            <source>Left out of the fit: session rows %1.</source>
            <translation>Von der Anpassung ausgelassen: Sitzungszeilen %1.</translation>
        </message>
        <message>
            <source>Identified parameters (±1σ)</source>
            <translation>Identifizierte Parameter (±1σ)</translation>
        </message>
        <message>
            <source>Parameter</source>
            <translation>Parameter</translation>
        </message>
        <message>
            <source>Estimate</source>
            <translation>Schätzwert</translation>
        </message>
        <message>
            <source>1σ</source>
            <translation>1σ</translation>
        </message>
        <message>
            <source>Determined</source>
            <translation>Bestimmt</translation>
        </message>
        <message>
            <source>Meaning</source>
            <translation>Bedeutung</translation>
        </message>
        <message>
            <source>well</source>
            <translation>gut</translation>
        </message>
        <message>
            <source>Every estimate is well determined (|estimate| ≥ 2σ and 1σ within the limits of %1 µm and %2 arcsec).</source>
            <translation>Alle Schätzwerte sind gut bestimmt (|Schätzwert| ≥ 2σ und 1σ innerhalb der Grenzen von %1 µm und %2 Bogensekunden).</translation>
        </message>
        <message>
            <source>Poorly determined (|estimate| &lt; 2σ, or 1σ above %1 µm or %2 arcsec), marked in red: %3.</source>
            <translation>Schlecht bestimmt (|Schätzwert| &lt; 2σ oder 1σ über %1 µm bzw. %2 Bogensekunden), rot markiert: %3.</translation>
        </message>
        <message>
            <source>What the data cannot determine</source>
            <translation>Was die Daten nicht bestimmen können</translation>
        </message>
        <message>
            <source>Stage 1</source>
            <translation>Stufe 1</translation>
        </message>
        <message>
            <source>Stage 2</source>
            <translation>Stufe 2</translation>
        </message>
        <message>
            <source>%1: one combination of parameters cannot be identified (rank %2 of %3):</source>
            <translation>%1: eine Parameterkombination kann nicht identifiziert werden (Rang %2 von %3):</translation>
        </message>
        <message numerus="yes">
            <source>%1: %n combinations of parameters cannot be identified (rank %2 of %3):</source>
            <translation>
                <numerusform>%1: %n Parameterkombination kann nicht identifiziert werden (Rang %2 von %3):</numerusform>
                <numerusform>%1: %n Parameterkombinationen können nicht identifiziert werden (Rang %2 von %3):</numerusform>
            </translation>
        </message>
        <message>
            <source>Every parameter combination is identified by this session.</source>
            <translation>Diese Sitzung identifiziert jede Parameterkombination.</translation>
        </message>
        <message>
            <source>Residuals</source>
            <translation>Residuen</translation>
        </message>
        <message>
            <source>Stage 1: measured minus modelled ball-bar length, %1 µm RMS.</source>
            <translation>Stufe 1: gemessene minus modellierte Kugelstablänge, %1 µm RMS.</translation>
        </message>
        <message>
            <source>Stage 2: measured minus modelled actuator readings d1, d2, d3, %1 µm RMS.</source>
            <translation>Stufe 2: gemessene minus modellierte Antriebswerte d1, d2, d3, %1 µm RMS.</translation>
        </message>
        <message>
            <source>The stored record holds no residuals of this stage.</source>
            <translation>Der gespeicherte Datensatz enthält keine Residuen dieser Stufe.</translation>
        </message>
        <message>
            <source>no limit</source>
            <translation>keine Grenze</translation>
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
            <source>unknown</source>
            <translation>unbekannt</translation>
        </message>
        <message>
            <source>backlash of %1</source>
            <translation>Umkehrspiel von %1</translation>
        </message>
        <message>
            <source>lag of %1</source>
            <translation>Schleppfehler von %1</translation>
        </message>
        <message>
            <source>cyclic error of %1</source>
            <translation>zyklischer Fehler von %1</translation>
        </message>
        <message>
            <source>cyclic error</source>
            <translation>zyklischer Fehler</translation>
        </message>
        <message>
            <source>Circular tests (ISO 230-4)</source>
            <translation>Kreisformtests (ISO 230-4)</translation>
        </message>
        <message>
            <source>No circular test belongs to this calibration: neither a test of the machine before it nor one that verifies it is stored.</source>
            <translation>Zu dieser Kalibrierung gehört kein Kreisformtest: weder ein Test der Maschine davor noch einer, der sie verifiziert, ist gespeichert.</translation>
        </message>
        <message>
            <source>No test of the machine before this calibration is stored.</source>
            <translation>Es ist kein Test der Maschine vor dieser Kalibrierung gespeichert.</translation>
        </message>
        <message>
            <source>No test verifies this calibration yet.</source>
            <translation>Noch kein Test verifiziert diese Kalibrierung.</translation>
        </message>
        <message>
            <source>Circular test: %1</source>
            <translation>Kreisformtest: %1</translation>
        </message>
        <message>
            <source> vs </source>
            <translation> gegen </translation>
        </message>
        <message>
            <source>Figure / condition</source>
            <translation>Kennwert / Bedingung</translation>
        </message>
        <message>
            <source>Diagnostics (1σ)</source>
            <translation>Diagnose (1σ)</translation>
        </message>
        <message>
            <source>Figure</source>
            <translation>Kennwert</translation>
        </message>
        <message>
            <source>Tolerance verdicts</source>
            <translation>Toleranzurteile</translation>
        </message>
        <message>
            <source>No acceptance limits set for this machine profile: no verdict.</source>
            <translation>Für dieses Maschinenprofil sind keine Abnahmegrenzen festgelegt: kein Urteil.</translation>
        </message>
        <message>
            <source>Test</source>
            <translation>Test</translation>
        </message>
        <message>
            <source>Value</source>
            <translation>Wert</translation>
        </message>
        <message>
            <source>Limit</source>
            <translation>Grenze</translation>
        </message>
        <message>
            <source>Margin</source>
            <translation>Abstand</translation>
        </message>
        <message>
            <source>Verdict</source>
            <translation>Urteil</translation>
        </message>
        <message>
            <source>—</source>
            <translation>—</translation>
        </message>
        <message>
            <source>overall</source>
            <translation>gesamt</translation>
        </message>
        <message>
            <source>Compensation</source>
            <translation>Kompensation</translation>
        </message>
        <message>
            <source>Compensation exported</source>
            <translation>Kompensation exportiert</translation>
        </message>
        <message>
            <source>Verified by</source>
            <translation>Verifiziert durch</translation>
        </message>
        <message>
            <source>no circular test yet</source>
            <translation>noch kein Kreisformtest</translation>
        </message>
        <message>
            <source>circular tests after compensation: %1</source>
            <translation>Kreisformtests nach der Kompensation: %1</translation>
        </message>
        <message>
            <source>Sign-off</source>
            <translation>Freigabe</translation>
        </message>
        <message>
            <source>Prepared by</source>
            <translation>Erstellt von</translation>
        </message>
        <message>
            <source>Date</source>
            <translation>Datum</translation>
        </message>
        <message>
            <source>Signature</source>
            <translation>Unterschrift</translation>
        </message>
        <message>
            <source>Checked by</source>
            <translation>Geprüft von</translation>
        </message>
        <message>
            <source>HybridCal %1 · calibration %2 · %3</source>
            <translation>HybridCal %1 · Kalibrierung %2 · %3</translation>
        </message>
        <message>
            <source>Calibration report</source>
            <translation>Kalibrierbericht</translation>
        </message>
        <message>
            <source>Calibration %1 of “%2”, generated %3</source>
            <translation>Kalibrierung %1 von „%2“, erstellt %3</translation>
        </message>
        <message>
            <source>Calibration report %1</source>
            <translation>Kalibrierbericht %1</translation>
        </message>
        <message>
            <source>cannot write the PDF report '%1': %2</source>
            <translation>der PDF-Bericht „%1“ kann nicht geschrieben werden: %2</translation>
        </message>
        <message>
            <source>cannot make the PDF report '%1'</source>
            <translation>der PDF-Bericht „%1“ kann nicht erstellt werden</translation>
        </message>
        <message>
            <source>cannot make the PDF report: %1</source>
            <translation>der PDF-Bericht kann nicht erstellt werden: %1</translation>
        </message>
        <message>
            <source>the PDF report '%1' could not be completed</source>
            <translation>der PDF-Bericht „%1“ konnte nicht fertiggestellt werden</translation>
        </message>
        <message>
            <source>the PDF report '%1' could not be made (it came out empty)</source>
            <translation>der PDF-Bericht „%1“ konnte nicht erstellt werden (er ist leer)</translation>
        </message>
        <message>
            <source>arcsec</source>
            <translation>Bogensekunden</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>%1 (since %2)</source>
            <translation>%1 (seit %2)</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>ja</translation>
        </message>
        <message>
            <source>not recorded (the calibration has been verified since)</source>
            <translation>nicht erfasst (die Kalibrierung wurde seither verifiziert)</translation>
        </message>
        <message>
            <source>no (rejected)</source>
            <translation>nein (verworfen)</translation>
        </message>
        <message>
            <source>no</source>
            <translation>nein</translation>
        </message>
        <message>
            <source>State</source>
            <translation>Stand</translation>
        </message>
        <message>
            <source>— %1</source>
            <translation>— %1</translation>
        </message>
        <message>
            <source>measured on the machine, assembled from %1</source>
            <translation>auf der Maschine gemessen, zusammengesetzt aus %1</translation>
        </message>
        <message>
            <source>task plan</source>
            <translation>Aufgabenplan</translation>
        </message>
        <message>
            <source>%1: %2 poses on %3 bars (%4 mm), tool tilt up to %5°</source>
            <translation>%1: %2 Posen auf %3 Stäben (%4 mm), Werkzeugneigung bis %5°</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CalibrationWizard</name>
        <message>
            <source>Guided calibration</source>
            <translation>Geführte Kalibrierung</translation>
        </message>
        <message>
            <source>The calibration has not been saved. Close the wizard and discard it?</source>
            <translation>Die Kalibrierung wurde nicht gespeichert. Assistenten schließen und die Kalibrierung verwerfen?</translation>
        </message>
        <message>
            <source>&amp;Help</source>
            <translation>&amp;Hilfe</translation>
        </message>
        <message>
            <source>the machine profile of session %1 is not stored</source>
            <translation>das Maschinenprofil der Sitzung %1 ist nicht gespeichert</translation>
        </message>
        <message>
            <source>session %1 holds no measurement</source>
            <translation>Sitzung %1 enthält keine Messung</translation>
        </message>
        <message>
            <source>calibration %1 was rejected (%2); it cannot be continued</source>
            <translation>Kalibrierung %1 wurde verworfen (%2); sie kann nicht fortgesetzt werden</translation>
        </message>
        <message>
            <source>no database is open</source>
            <translation>keine Datenbank ist geöffnet</translation>
        </message>
        <message>
            <source>the report of calibration %1 cannot be read: %2</source>
            <translation>der Bericht der Kalibrierung %1 ist nicht lesbar: %2</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CalibrationsPage</name>
        <message>
            <source>Id</source>
            <translation>Nr.</translation>
        </message>
        <message>
            <source>Session</source>
            <translation>Sitzung</translation>
        </message>
        <message>
            <source>Created</source>
            <translation>Erstellt</translation>
        </message>
        <message>
            <source>Rank 1 / 2</source>
            <translation>Rang 1 / 2</translation>
        </message>
        <message>
            <source>Residual 1</source>
            <translation>Residuum 1</translation>
        </message>
        <message>
            <source>Residual 2</source>
            <translation>Residuum 2</translation>
        </message>
        <message>
            <source>Version</source>
            <translation>Version</translation>
        </message>
        <message>
            <source>Calibrations</source>
            <translation>Kalibrierungen</translation>
        </message>
        <message>
            <source>Calibration %1 of session %2 (%3): stage 1 rank %4 of %5, residual %6 RMS; stage 2 rank %7 of %8, residual %9 RMS.</source>
            <translation>Kalibrierung %1 der Sitzung %2 (%3): Stufe 1 Rang %4 von %5, Residuum %6 RMS; Stufe 2 Rang %7 von %8, Residuum %9 RMS.</translation>
        </message>
        <message>
            <source>&lt;h3&gt;Calibration %1 of session %2&lt;/h3&gt;&lt;p&gt;Stage 1 rank %3 of %4, residual %5 RMS; stage 2 rank %6 of %7, residual %8 RMS. HybridCal %9.&lt;/p&gt;</source>
            <translation>&lt;h3&gt;Kalibrierung %1 der Sitzung %2&lt;/h3&gt;&lt;p&gt;Stufe 1 Rang %3 von %4, Residuum %5 RMS; Stufe 2 Rang %6 von %7, Residuum %8 RMS. HybridCal %9.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>&lt;table cellspacing=0 cellpadding=3&gt;&lt;tr&gt;&lt;th align=left&gt;Parameter&lt;/th&gt;&lt;th align=right&gt;Estimate&lt;/th&gt;&lt;th align=right&gt;1σ&lt;/th&gt;&lt;th align=left&gt;Meaning&lt;/th&gt;&lt;/tr&gt;</source>
            <translation>&lt;table cellspacing=0 cellpadding=3&gt;&lt;tr&gt;&lt;th align=left&gt;Parameter&lt;/th&gt;&lt;th align=right&gt;Schätzwert&lt;/th&gt;&lt;th align=right&gt;1σ&lt;/th&gt;&lt;th align=left&gt;Bedeutung&lt;/th&gt;&lt;/tr&gt;</translation>
        </message>
        <message>
            <source>&amp;Compensate a program…</source>
            <translation>Programm &amp;kompensieren…</translation>
        </message>
        <message>
            <source>Recompute a part program on the selected calibration's model</source>
            <translation>Ein Teileprogramm auf dem Modell der gewählten Kalibrierung neu berechnen</translation>
        </message>
        <message>
            <source>no calibration is selected</source>
            <translation>es ist keine Kalibrierung ausgewählt</translation>
        </message>
        <message>
            <source>calibration %1</source>
            <translation>Kalibrierung %1</translation>
        </message>
        <message>
            <source>Compensate a program</source>
            <translation>Programm kompensieren</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;No calibration yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Run Calibration → Guided calibration…: it plans the poses, acquires or imports the session, identifies the errors and stores the calibration here.&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Noch keine Kalibrierung.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Starten Sie Kalibrierung → Geführte Kalibrierung…: sie plant die Posen, erfasst oder importiert die Sitzung, identifiziert die Fehler und speichert die Kalibrierung hier.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>Export PDF &amp;report…</source>
            <translation>PDF-&amp;Bericht exportieren…</translation>
        </message>
        <message>
            <source>Write the complete report of the selected calibration as a PDF file</source>
            <translation>Den vollständigen Bericht der ausgewählten Kalibrierung als PDF-Datei schreiben</translation>
        </message>
        <message>
            <source>calibration-%1-report.pdf</source>
            <translation>kalibrierung-%1-bericht.pdf</translation>
        </message>
        <message>
            <source>Export PDF report</source>
            <translation>PDF-Bericht exportieren</translation>
        </message>
        <message>
            <source>PDF files (*.pdf)</source>
            <translation>PDF-Dateien (*.pdf)</translation>
        </message>
        <message>
            <source>a report is being written already</source>
            <translation>es wird bereits ein Bericht geschrieben</translation>
        </message>
        <message>
            <source>no database is open</source>
            <translation>es ist keine Datenbank geöffnet</translation>
        </message>
        <message>
            <source>The report was not written: %1.</source>
            <translation>Der Bericht wurde nicht geschrieben: %1.</translation>
        </message>
        <message>
            <source>Report written to %1</source>
            <translation>Bericht geschrieben nach %1</translation>
        </message>
        <message>
            <source>The report was not written: %1</source>
            <translation>Der Bericht wurde nicht geschrieben: %1</translation>
        </message>
        <message>
            <source>canceled</source>
            <translation>abgebrochen</translation>
        </message>
        <message>
            <source>Writing the report of calibration %1…</source>
            <translation>Der Bericht der Kalibrierung %1 wird geschrieben…</translation>
        </message>
        <message>
            <source>Machine</source>
            <translation>Maschine</translation>
        </message>
        <message>
            <source>Compare &amp;with…</source>
            <translation>&amp;Vergleichen mit…</translation>
        </message>
        <message>
            <source>Compare what the selected calibration and another one predict over the workspace</source>
            <translation>Vergleichen, was die gewählte und eine andere Kalibrierung im Arbeitsraum vorhersagen</translation>
        </message>
        <message>
            <source>Calibration %1 (%2, %3)</source>
            <translation>Kalibrierung %1 (%2, %3)</translation>
        </message>
        <message>
            <source>Compare with…</source>
            <translation>Vergleichen mit…</translation>
        </message>
        <message>
            <source>Compare calibration %1 with:</source>
            <translation>Kalibrierung %1 vergleichen mit:</translation>
        </message>
        <message>
            <source>State</source>
            <translation>Stand</translation>
        </message>
        <message>
            <source>Export parameter file</source>
            <translation>Parameterdatei exportieren</translation>
        </message>
        <message>
            <source>Parameter files (*.json)</source>
            <translation>Parameterdateien (*.json)</translation>
        </message>
        <message>
            <source>Test %1: %2, %3, G %4</source>
            <translation>Test %1: %2, %3, G %4</translation>
        </message>
        <message>
            <source>Verify with a trace</source>
            <translation>Mit einem Messschrieb verifizieren</translation>
        </message>
        <message>
            <source>The circular test measured with this calibration's compensation:</source>
            <translation>Der Kreisformtest, gemessen mit der Kompensation dieser Kalibrierung:</translation>
        </message>
        <message>
            <source>Mark rejected</source>
            <translation>Als verworfen markieren</translation>
        </message>
        <message>
            <source>Why is this calibration rejected?</source>
            <translation>Warum wird diese Kalibrierung verworfen?</translation>
        </message>
        <message>
            <source>&amp;Export parameter file…</source>
            <translation>Parameterdatei &amp;exportieren…</translation>
        </message>
        <message>
            <source>Write the selected calibration's parameter file (hybridcal-params/1) for the controller</source>
            <translation>Die Parameterdatei (hybridcal-params/1) der gewählten Kalibrierung für die Steuerung schreiben</translation>
        </message>
        <message>
            <source>&amp;Verify with a trace…</source>
            <translation>Mit einem Messschrieb &amp;verifizieren…</translation>
        </message>
        <message>
            <source>Link a stored circular test, measured with the compensation loaded, to the selected calibration</source>
            <translation>Einen gespeicherten Kreisformtest, gemessen mit geladener Kompensation, der gewählten Kalibrierung zuordnen</translation>
        </message>
        <message>
            <source>Mark &amp;rejected…</source>
            <translation>Als ver&amp;worfen markieren…</translation>
        </message>
        <message>
            <source>Reject the selected calibration, saying why; it can no longer be exported or verified</source>
            <translation>Die gewählte Kalibrierung mit Begründung verwerfen; sie kann danach weder exportiert noch verifiziert werden</translation>
        </message>
        <message>
            <source>measured</source>
            <translation>gemessen</translation>
        </message>
        <message>
            <source>identified</source>
            <translation>identifiziert</translation>
        </message>
        <message>
            <source>compensation exported</source>
            <translation>Kompensation exportiert</translation>
        </message>
        <message>
            <source>verified</source>
            <translation>verifiziert</translation>
        </message>
        <message>
            <source>rejected</source>
            <translation>verworfen</translation>
        </message>
        <message>
            <source>%1 was written, but the calibration's state was not stored: %2</source>
            <translation>%1 wurde geschrieben, aber der Stand der Kalibrierung wurde nicht gespeichert: %2</translation>
        </message>
        <message>
            <source>Parameter file of calibration %1 written to %2.</source>
            <translation>Parameterdatei der Kalibrierung %1 nach %2 geschrieben.</translation>
        </message>
        <message>
            <source>Circular test %1 verifies calibration %2.</source>
            <translation>Kreisformtest %1 verifiziert Kalibrierung %2.</translation>
        </message>
        <message>
            <source>Calibration %1 is rejected.</source>
            <translation>Kalibrierung %1 ist verworfen.</translation>
        </message>
        <message>
            <source>No stored circular test of this machine is free to verify it. Import the trace measured with the compensation loaded (File → Import circular-test trace…), then verify again.</source>
            <translation>Kein gespeicherter Kreisformtest dieser Maschine ist frei, um sie zu verifizieren. Importieren Sie den mit geladener Kompensation gemessenen Messschrieb (Datei → Kreisformtest-Messschrieb importieren…) und verifizieren Sie dann erneut.</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;State:&lt;/b&gt; rejected (%1).&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Stand:&lt;/b&gt; verworfen (%1).&lt;/p&gt;</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;State:&lt;/b&gt; %1.&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Stand:&lt;/b&gt; %1.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>Compensate</source>
            <translation>Kompensieren</translation>
        </message>
        <message>
            <source>PDF report</source>
            <translation>PDF-Bericht</translation>
        </message>
        <message>
            <source>Compare</source>
            <translation>Vergleichen</translation>
        </message>
        <message>
            <source>Parameter file</source>
            <translation>Parameterdatei</translation>
        </message>
        <message>
            <source>Verify</source>
            <translation>Verifizieren</translation>
        </message>
        <message>
            <source>Reject</source>
            <translation>Verwerfen</translation>
        </message>
        <message>
            <source>&amp;Open in wizard…</source>
            <translation>Im Assistenten ö&amp;ffnen…</translation>
        </message>
        <message>
            <source>Open</source>
            <translation>Öffnen</translation>
        </message>
        <message>
            <source>Continue the selected calibration in the guided calibration at its next step (also: double-click)</source>
            <translation>Die gewählte Kalibrierung in der geführten Kalibrierung bei ihrem nächsten Schritt fortsetzen (auch: Doppelklick)</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>The parameter file was not exported</source>
            <translation>Die Parameterdatei wurde nicht exportiert</translation>
        </message>
        <message>
            <source>The calibration was not verified</source>
            <translation>Die Kalibrierung wurde nicht verifiziert</translation>
        </message>
        <message>
            <source>The calibration was not rejected</source>
            <translation>Die Kalibrierung wurde nicht verworfen</translation>
        </message>
        <message>
            <source>The calibration cannot be used</source>
            <translation>Die Kalibrierung kann nicht verwendet werden</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CircularFiguresModel</name>
        <message>
            <source>%1 µm</source>
            <translation>%1 µm</translation>
        </message>
        <message>
            <source>Radial deviation F max</source>
            <translation>Radialabweichung F max</translation>
        </message>
        <message>
            <source>Radial deviation F min</source>
            <translation>Radialabweichung F min</translation>
        </message>
        <message>
            <source>Circular deviation G, CCW</source>
            <translation>Kreisformabweichung G, GUZS</translation>
        </message>
        <message>
            <source>Circular deviation G, CW</source>
            <translation>Kreisformabweichung G, UZS</translation>
        </message>
        <message>
            <source>Bi-directional G(b)</source>
            <translation>Bidirektionale Abweichung G(b)</translation>
        </message>
        <message>
            <source>Minimum-zone G</source>
            <translation>G nach Minimalzone</translation>
        </message>
        <message>
            <source>Circular hysteresis H</source>
            <translation>Umkehrspanne H</translation>
        </message>
        <message>
            <source>Centre offset, first axis</source>
            <translation>Mittelpunktversatz, erste Achse</translation>
        </message>
        <message>
            <source>Centre offset, second axis</source>
            <translation>Mittelpunktversatz, zweite Achse</translation>
        </message>
        <message>
            <source>Radius</source>
            <translation>Radius</translation>
        </message>
        <message>
            <source>Plane</source>
            <translation>Ebene</translation>
        </message>
        <message>
            <source>Centre</source>
            <translation>Mittelpunkt</translation>
        </message>
        <message>
            <source>Feed</source>
            <translation>Vorschub</translation>
        </message>
        <message>
            <source>Samples</source>
            <translation>Messpunkte</translation>
        </message>
        <message>
            <source>Mode</source>
            <translation>Modus</translation>
        </message>
        <message>
            <source>Date</source>
            <translation>Datum</translation>
        </message>
        <message>
            <source>Instrument</source>
            <translation>Messgerät</translation>
        </message>
        <message>
            <source>Temperature</source>
            <translation>Temperatur</translation>
        </message>
        <message>
            <source>not measured</source>
            <translation>nicht gemessen</translation>
        </message>
        <message>
            <source>one direction only</source>
            <translation>nur eine Richtung</translation>
        </message>
        <message>
            <source>%1 mm</source>
            <translation>%1 mm</translation>
        </message>
        <message>
            <source>(%1, %2, %3) mm</source>
            <translation>(%1, %2, %3) mm</translation>
        </message>
        <message>
            <source>%1 mm/min</source>
            <translation>%1 mm/min</translation>
        </message>
        <message>
            <source>not recorded</source>
            <translation>nicht erfasst</translation>
        </message>
        <message>
            <source>%1 %2 (%3°)</source>
            <translation>%1 %2 (%3°)</translation>
        </message>
        <message>
            <source>CCW</source>
            <translation>GUZS</translation>
        </message>
        <message>
            <source>CW</source>
            <translation>UZS</translation>
        </message>
        <message>
            <source>simulated, actuators commanded</source>
            <translation>simuliert, Antriebspositionen vorgegeben</translation>
        </message>
        <message>
            <source>simulated, central-leg servo</source>
            <translation>simuliert, Regelung über die Geber des Mittelbeins</translation>
        </message>
        <message>
            <source>measured</source>
            <translation>gemessen</translation>
        </message>
        <message>
            <source>%1 °C</source>
            <translation>%1 °C</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CircularReportPdf</name>
        <message>
            <source>cannot write the PDF report '%1': %2</source>
            <translation>der PDF-Bericht '%1' kann nicht geschrieben werden: %2</translation>
        </message>
        <message>
            <source>Machine: %1 · generated %2 · ISO 230-4 circular test</source>
            <translation>Maschine: %1 · erstellt %2 · Kreisformtest nach ISO 230-4</translation>
        </message>
        <message>
            <source>not named</source>
            <translation>ohne Namen</translation>
        </message>
        <message>
            <source>Figure / condition</source>
            <translation>Kennwert / Bedingung</translation>
        </message>
        <message>
            <source>Calibration summary</source>
            <translation>Zusammenfassung der Kalibrierung</translation>
        </message>
        <message>
            <source>cannot make the PDF report: %1</source>
            <translation>Der PDF-Bericht kann nicht erstellt werden: %1</translation>
        </message>
        <message>
            <source>Diagnostics (1σ)</source>
            <translation>Diagnose (1σ)</translation>
        </message>
        <message>
            <source>Tolerances</source>
            <translation>Toleranzen</translation>
        </message>
        <message>
            <source>cannot make the PDF report: the PDF writer did not start</source>
            <translation>der PDF-Bericht kann nicht erstellt werden: der PDF-Schreiber startete nicht</translation>
        </message>
        <message>
            <source>the PDF report could not be completed</source>
            <translation>der PDF-Bericht konnte nicht fertiggestellt werden</translation>
        </message>
        <message>
            <source>the PDF report could not be made (it came out empty)</source>
            <translation>der PDF-Bericht konnte nicht erstellt werden (er war leer)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CircularReportViewer</name>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>Import trace…</source>
            <translation>Messschrieb importieren…</translation>
        </message>
        <message>
            <source>Load a measured circular-test trace (CSV, conventions §4)</source>
            <translation>Gemessenen Kreisformtest-Messschrieb laden (CSV, Konventionen §4)</translation>
        </message>
        <message>
            <source>Remove least-squares circle</source>
            <translation>Ausgleichskreis entfernen</translation>
        </message>
        <message>
            <source>Plot the deviation from each direction's least-squares circle (centre and radius), whose peak-to-valley is G, instead of the deviation from the nominal circle about the instrument centre</source>
            <translation>Statt der Abweichung vom Nennkreis um den Mittelpunkt des Messgeräts die Abweichung vom Ausgleichskreis jeder Richtung (Mittelpunkt und Radius) darstellen, deren Spitze-Tal-Wert G ist</translation>
        </message>
        <message>
            <source>  Scale:</source>
            <translation>  Maßstab:</translation>
        </message>
        <message>
            <source>auto</source>
            <translation>auto</translation>
        </message>
        <message>
            <source> µm/div</source>
            <translation> µm/Teilung</translation>
        </message>
        <message>
            <source>Micrometres per division of the polar plot (auto: fits the largest deviation)</source>
            <translation>Mikrometer je Teilung des Polardiagramms (auto: passend zur größten Abweichung)</translation>
        </message>
        <message>
            <source>Export PNG…</source>
            <translation>PNG exportieren…</translation>
        </message>
        <message>
            <source>Export PDF report…</source>
            <translation>PDF-Bericht exportieren…</translation>
        </message>
        <message>
            <source>Tick the tests to overlay (any two to compare)</source>
            <translation>Die zu überlagernden Tests ankreuzen (zwei beliebige zum Vergleich)</translation>
        </message>
        <message>
            <source>Tests shown</source>
            <translation>Angezeigte Tests</translation>
        </message>
        <message>
            <source>ISO 230-4 figures and test conditions</source>
            <translation>Kennwerte nach ISO 230-4 und Prüfbedingungen</translation>
        </message>
        <message>
            <source>Circular test</source>
            <translation>Kreisformtest</translation>
        </message>
        <message>
            <source>Circular test: %1</source>
            <translation>Kreisformtest: %1</translation>
        </message>
        <message>
            <source> vs </source>
            <translation> vs. </translation>
        </message>
        <message>
            <source>Circular test report</source>
            <translation>Kreisformtest-Bericht</translation>
        </message>
        <message>
            <source>Import circular-test trace</source>
            <translation>Kreisformtest-Messschrieb importieren</translation>
        </message>
        <message>
            <source>Trace files (*.csv);;All files (*)</source>
            <translation>Messschrieb-Dateien (*.csv);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Imported %1</source>
            <translation>%1 importiert</translation>
        </message>
        <message>
            <source>Reading %1…</source>
            <translation>%1 wird gelesen…</translation>
        </message>
        <message>
            <source>Export polar plot</source>
            <translation>Polardiagramm exportieren</translation>
        </message>
        <message>
            <source>PNG images (*.png)</source>
            <translation>PNG-Bilder (*.png)</translation>
        </message>
        <message>
            <source>Saved %1</source>
            <translation>%1 gespeichert</translation>
        </message>
        <message>
            <source>Export PDF report</source>
            <translation>PDF-Bericht exportieren</translation>
        </message>
        <message>
            <source>PDF documents (*.pdf)</source>
            <translation>PDF-Dokumente (*.pdf)</translation>
        </message>
        <message>
            <source>cannot write the image '%1': %2</source>
            <translation>das Bild „%1“ kann nicht geschrieben werden: %2</translation>
        </message>
        <message>
            <source>  Overlay:</source>
            <translation>  Überlagerung:</translation>
        </message>
        <message>
            <source>Draw the fitted signature of an axis effect over each test, or the test with the fitted axis effects removed: what the machine would draw once they were fixed</source>
            <translation>Die angepasste Signatur eines Achseffekts über jeden Test zeichnen, oder den Test ohne die angepassten Achseffekte: was die Maschine zeichnen würde, wenn sie behoben wären</translation>
        </message>
        <message>
            <source>Backlash, servo lag and cyclic error of the plane and of the machine's five axes, with 1σ; a figure the test cannot see shows — (its tooltip says why)</source>
            <translation>Umkehrspiel, Schleppfehler und zyklischer Fehler der Ebene und der fünf Maschinenachsen, mit 1σ; eine Kenngröße, die der Test nicht erfassen kann, zeigt — (ihr Tooltip nennt den Grund)</translation>
        </message>
        <message>
            <source>none</source>
            <translation>keine</translation>
        </message>
        <message>
            <source>axis effects removed</source>
            <translation>Achseffekte entfernt</translation>
        </message>
        <message>
            <source>%1, axis effects removed</source>
            <translation>%1, Achseffekte entfernt</translation>
        </message>
        <message>
            <source>%1, %2</source>
            <translation>%1, %2</translation>
        </message>
        <message>
            <source>Pass or fail against the machine profile's tolerances, with the margin; unknown where the test cannot see the figure</source>
            <translation>Bestanden oder nicht gegen die Toleranzen des Maschinenprofils, mit der Reserve; unbekannt, wo der Test den Kennwert nicht erfasst</translation>
        </message>
        <message>
            <source>Tolerances of the machine profile</source>
            <translation>Toleranzen des Maschinenprofils</translation>
        </message>
        <message>
            <source>Diagnostics (1σ; µm unless noted)</source>
            <translation>Diagnose (1σ; µm, sofern nicht angegeben)</translation>
        </message>
        <message>
            <source>Diagnostics: plane and machine axes (1σ)</source>
            <translation>Diagnose: Ebene und Maschinenachsen (1σ)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CircularTestsPage</name>
        <message>
            <source>—</source>
            <translation>—</translation>
        </message>
        <message>
            <source>Id</source>
            <translation>Nr.</translation>
        </message>
        <message>
            <source>Label</source>
            <translation>Bezeichnung</translation>
        </message>
        <message>
            <source>Created</source>
            <translation>Erstellt</translation>
        </message>
        <message>
            <source>Mode</source>
            <translation>Modus</translation>
        </message>
        <message>
            <source>Radius</source>
            <translation>Radius</translation>
        </message>
        <message>
            <source>G</source>
            <translation>G</translation>
        </message>
        <message>
            <source>G(b)</source>
            <translation>G(b)</translation>
        </message>
        <message>
            <source>Calibration</source>
            <translation>Kalibrierung</translation>
        </message>
        <message>
            <source>Circular tests</source>
            <translation>Kreisformtests</translation>
        </message>
        <message>
            <source>No database is open.</source>
            <translation>Es ist keine Datenbank geöffnet.</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;No circular test yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Import a ball-bar trace (File → Import circular-test trace…) to see its ISO 230-4 figures, or verify a calibration in the guided calibration.&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Noch kein Kreisformtest.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Importieren Sie einen Kugelstab-Messschrieb (Datei → Kreisformtest-Messschrieb importieren…), um seine Kennwerte nach ISO 230-4 zu sehen, oder verifizieren Sie eine Kalibrierung in der geführten Kalibrierung.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>Verdict</source>
            <translation>Bewertung</translation>
        </message>
        <message>
            <source>no limit</source>
            <translation>keine Grenze</translation>
        </message>
        <message>
            <source>axes: open the test</source>
            <translation>Achsen: Test öffnen</translation>
        </message>
        <message>
            <source>%1; axes: open the test</source>
            <translation>%1; Achsen: Test öffnen</translation>
        </message>
        <message>
            <source>Machine</source>
            <translation>Maschine</translation>
        </message>
        <message>
            <source>&amp;Link to calibration…</source>
            <translation>Einer Kalibrierung &amp;zuordnen…</translation>
        </message>
        <message>
            <source>The selected test was measured with a calibration's compensation loaded: link it, and the calibration is verified</source>
            <translation>Der gewählte Test wurde mit der geladenen Kompensation einer Kalibrierung gemessen: zuordnen, und die Kalibrierung ist verifiziert</translation>
        </message>
        <message>
            <source>Calibration %1 of session %2 (%3), %4</source>
            <translation>Kalibrierung %1 der Sitzung %2 (%3), %4</translation>
        </message>
        <message>
            <source>Link to calibration</source>
            <translation>Einer Kalibrierung zuordnen</translation>
        </message>
        <message>
            <source>The calibration whose compensation was loaded when this test was measured:</source>
            <translation>Die Kalibrierung, deren Kompensation beim Messen dieses Tests geladen war:</translation>
        </message>
        <message>
            <source>no circular test is selected</source>
            <translation>kein Kreisformtest ist gewählt</translation>
        </message>
        <message>
            <source>Circular test %1 verifies calibration %2.</source>
            <translation>Kreisformtest %1 verifiziert Kalibrierung %2.</translation>
        </message>
        <message>
            <source>This machine has no calibration that can be verified (none stored, or all rejected).</source>
            <translation>Diese Maschine hat keine Kalibrierung, die verifiziert werden kann (keine gespeichert oder alle verworfen).</translation>
        </message>
        <message>
            <source>The test was not linked: %1</source>
            <translation>Der Test wurde nicht zugeordnet: %1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ComparisonDialog</name>
        <message>
            <source>Compare calibration %1 with %2</source>
            <translation>Kalibrierung %1 mit %2 vergleichen</translation>
        </message>
        <message>
            <source>Comparing what the two calibrations predict over the workspace…</source>
            <translation>Vergleich der Vorhersagen beider Kalibrierungen im Arbeitsraum…</translation>
        </message>
        <message>
            <source>Prediction</source>
            <translation>Vorhersage</translation>
        </message>
        <message>
            <source>Max |B − A|</source>
            <translation>Max. |B − A|</translation>
        </message>
        <message>
            <source>RMS</source>
            <translation>RMS</translation>
        </message>
        <message>
            <source>Max 1σ</source>
            <translation>Max. 1σ</translation>
        </message>
        <message>
            <source>Max |B − A| / σ</source>
            <translation>Max. |B − A| / σ</translation>
        </message>
        <message>
            <source>Exceeds</source>
            <translation>Überschritten</translation>
        </message>
        <message>
            <source>pose of the workspace grid</source>
            <translation>Pose des Arbeitsraumrasters</translation>
        </message>
        <message>
            <source>|B − A| / combined σ</source>
            <translation>|B − A| / kombiniertes σ</translation>
        </message>
        <message>
            <source>The calibrations cannot be compared: %1</source>
            <translation>Die Kalibrierungen lassen sich nicht vergleichen: %1</translation>
        </message>
        <message>
            <source>actuator %1</source>
            <translation>Antrieb %1</translation>
        </message>
        <message>
            <source>tool tip %1 (aligned)</source>
            <translation>Werkzeugspitze %1 (ausgerichtet)</translation>
        </message>
        <message>
            <source>yes</source>
            <translation>ja</translation>
        </message>
        <message>
            <source>no</source>
            <translation>nein</translation>
        </message>
        <message>
            <source>&lt;b&gt;The calibrations differ:&lt;/b&gt; somewhere in the workspace their predictions are further apart than their combined uncertainty allows (|B − A| &gt; %1 σ, the %2 % bound over all %3 poses).</source>
            <translation>&lt;b&gt;Die Kalibrierungen unterscheiden sich:&lt;/b&gt; irgendwo im Arbeitsraum liegen ihre Vorhersagen weiter auseinander, als ihre kombinierte Unsicherheit zulässt (|B − A| &gt; %1 σ, die %2-%-Schranke über alle %3 Posen).</translation>
        </message>
        <message>
            <source>&lt;b&gt;The calibrations agree&lt;/b&gt; within their combined uncertainty (|B − A| ≤ %1 σ, the %2 % bound over all %3 poses).</source>
            <translation>&lt;b&gt;Die Kalibrierungen stimmen überein&lt;/b&gt; im Rahmen ihrer kombinierten Unsicherheit (|B − A| ≤ %1 σ, die %2-%-Schranke über alle %3 Posen).</translation>
        </message>
        <message>
            <source>Tool tips compared after the best rigid alignment (%1″, %2 µm). The uncertainty is recomputed from each calibration's session, linearised at its estimate: the store keeps only the 1σ.</source>
            <translation>Werkzeugspitzen nach der besten Starrkörper-Ausrichtung verglichen (%1″, %2 µm). Die Unsicherheit wird aus der Sitzung jeder Kalibrierung neu berechnet, linearisiert an ihrer Schätzung: gespeichert ist nur das 1σ.</translation>
        </message>
        <message>
            <source>actuators (largest of d1 d2 d3)</source>
            <translation>Antriebe (größtes von d1 d2 d3)</translation>
        </message>
        <message>
            <source>tool tip (largest of x y z)</source>
            <translation>Werkzeugspitze (größtes von x y z)</translation>
        </message>
        <message>
            <source>bound (%1 %)</source>
            <translation>Schranke (%1 %)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CompensateDialog</name>
        <message>
            <source>Compensate a program</source>
            <translation>Programm kompensieren</translation>
        </message>
        <message>
            <source>tool path: CSV, G-code or APT CL data</source>
            <translation>Werkzeugbahn: CSV, G-Code oder APT-CL-Daten</translation>
        </message>
        <message>
            <source>axis program to write (.nc)</source>
            <translation>zu schreibendes Achsprogramm (.nc)</translation>
        </message>
        <message>
            <source>Browse…</source>
            <translation>Durchsuchen…</translation>
        </message>
        <message>
            <source>tool tip</source>
            <translation>Werkzeugspitze</translation>
        </message>
        <message>
            <source>tool axis</source>
            <translation>Werkzeugachse</translation>
        </message>
        <message>
            <source>&amp;Tool path:</source>
            <translation>&amp;Werkzeugbahn:</translation>
        </message>
        <message>
            <source>&amp;Output program:</source>
            <translation>&amp;Ausgabeprogramm:</translation>
        </message>
        <message>
            <source>Work-piece frame:</source>
            <translation>Werkstück-Koordinatensystem:</translation>
        </message>
        <message>
            <source>Tolerances:</source>
            <translation>Toleranzen:</translation>
        </message>
        <message>
            <source>Model: %1 of profile “%2”, identified on the virtual prototype: the deviation is predicted on it.</source>
            <translation>Modell: %1 des Profils „%2“, am virtuellen Prototyp identifiziert: Die Abweichung wird an ihm vorhergesagt.</translation>
        </message>
        <message>
            <source>Model: %1 of profile “%2”: the correction against the nominal program is shown.</source>
            <translation>Modell: %1 des Profils „%2“: Gezeigt wird die Korrektur gegenüber dem Nennprogramm.</translation>
        </message>
        <message>
            <source>&amp;Compensate</source>
            <translation>&amp;Kompensieren</translation>
        </message>
        <message>
            <source>Cancel</source>
            <translation>Abbrechen</translation>
        </message>
        <message>
            <source>Close</source>
            <translation>Schließen</translation>
        </message>
        <message>
            <source>Path, XY projection</source>
            <translation>Bahn, XY-Projektion</translation>
        </message>
        <message>
            <source>x (mm)</source>
            <translation>x (mm)</translation>
        </message>
        <message>
            <source>y (mm)</source>
            <translation>y (mm)</translation>
        </message>
        <message>
            <source>Path, XZ projection</source>
            <translation>Bahn, XZ-Projektion</translation>
        </message>
        <message>
            <source>z (mm)</source>
            <translation>z (mm)</translation>
        </message>
        <message>
            <source>Predicted deviation along the path</source>
            <translation>Vorhergesagte Abweichung entlang der Bahn</translation>
        </message>
        <message>
            <source>path length (mm)</source>
            <translation>Bahnlänge (mm)</translation>
        </message>
        <message>
            <source>deviation (µm)</source>
            <translation>Abweichung (µm)</translation>
        </message>
        <message>
            <source>Tool path to compensate</source>
            <translation>Zu kompensierende Werkzeugbahn</translation>
        </message>
        <message>
            <source>Tool paths (*.csv *.nc *.ngc *.gcode *.tap *.apt *.cls *.cl);;All files (*)</source>
            <translation>Werkzeugbahnen (*.csv *.nc *.ngc *.gcode *.tap *.apt *.cls *.cl);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Compensated axis program</source>
            <translation>Kompensiertes Achsprogramm</translation>
        </message>
        <message>
            <source>Axis programs (*.nc);;All files (*)</source>
            <translation>Achsprogramme (*.nc);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Choose the tool path to compensate (an existing file).</source>
            <translation>Wählen Sie die zu kompensierende Werkzeugbahn (eine vorhandene Datei).</translation>
        </message>
        <message>
            <source>Choose the axis program to write.</source>
            <translation>Wählen Sie das zu schreibende Achsprogramm.</translation>
        </message>
        <message>
            <source>The program cannot replace the tool path it is computed from.</source>
            <translation>Das Programm kann nicht die Werkzeugbahn ersetzen, aus der es berechnet wird.</translation>
        </message>
        <message>
            <source>Compensating %1…</source>
            <translation>%1 wird kompensiert…</translation>
        </message>
        <message>
            <source>Not compensated: %1</source>
            <translation>Nicht kompensiert: %1</translation>
        </message>
        <message>
            <source>Canceled: no program was written.</source>
            <translation>Abgebrochen: Es wurde kein Programm geschrieben.</translation>
        </message>
        <message>
            <source>Written %1; evaluating the path…</source>
            <translation>%1 geschrieben; die Bahn wird ausgewertet…</translation>
        </message>
        <message>
            <source>The program was written, but the path could not be evaluated: %1</source>
            <translation>Das Programm wurde geschrieben, aber die Bahn konnte nicht ausgewertet werden: %1</translation>
        </message>
        <message>
            <source>The program was written; its evaluation was canceled.</source>
            <translation>Das Programm wurde geschrieben; seine Auswertung wurde abgebrochen.</translation>
        </message>
        <message>
            <source>The result appears here once the program is compensated.</source>
            <translation>Das Ergebnis erscheint hier, sobald das Programm kompensiert ist.</translation>
        </message>
        <message>
            <source>before compensation (nominal program)</source>
            <translation>vor der Kompensation (Nennprogramm)</translation>
        </message>
        <message>
            <source>correction: nominal program on the model</source>
            <translation>Korrektur: Nennprogramm auf dem Modell</translation>
        </message>
        <message>
            <source>after compensation</source>
            <translation>nach der Kompensation</translation>
        </message>
        <message>
            <source>%1 %2 … %3 mm (stroke %4 … %5 mm)&lt;br&gt;</source>
            <translation>%1 %2 … %3 mm (Hub %4 … %5 mm)&lt;br&gt;</translation>
        </message>
        <message>
            <source>θ4 %1° … %2° (unlimited)&lt;br&gt;θ5 %3° … %4° (wrist limit ±%5°)</source>
            <translation>θ4 %1° … %2° (unbegrenzt)&lt;br&gt;θ5 %3° … %4° (Handgelenkgrenze ±%5°)</translation>
        </message>
        <message>
            <source>&lt;b&gt;On the virtual prototype&lt;/b&gt;, at the input points: before %1 max (%2 RMS), after %3 max (%4 RMS); after the best rigid alignment of the set-up: before %5, after %6.</source>
            <translation>&lt;b&gt;Am virtuellen Prototyp&lt;/b&gt;, an den Eingabepunkten: vorher %1 max. (%2 RMS), nachher %3 max. (%4 RMS); nach bester Starrkörperausrichtung der Aufspannung: vorher %5, nachher %6.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Correction&lt;/b&gt; of the calibration along the path (the nominal program on the calibrated model): %1 max (%2 RMS); %3 after the best rigid alignment of the set-up.</source>
            <translation>&lt;b&gt;Korrektur&lt;/b&gt; der Kalibrierung entlang der Bahn (das Nennprogramm auf dem kalibrierten Modell): %1 max. (%2 RMS); %3 nach bester Starrkörperausrichtung der Aufspannung.</translation>
        </message>
        <message>
            <source> (%1 of them shown, evenly spaced)</source>
            <translation> (davon %1 gleichmäßig verteilt dargestellt)</translation>
        </message>
        <message>
            <source>&lt;b&gt;%1&lt;/b&gt; (%2): %3 input items, %4 points%5 → %6 blocks, %7 motion blocks, %8 inserted.&lt;br&gt;On the model: largest chord deviation %9, largest angle deviation %10″ (tolerances %11, %12″). Run time %13 s at the programmed feeds; computed in %14 s.&lt;br&gt;%15%16&lt;br&gt;%17</source>
            <translation>&lt;b&gt;%1&lt;/b&gt; (%2): %3 Eingabeelemente, %4 Punkte%5 → %6 Sätze, %7 Bewegungssätze, %8 eingefügt.&lt;br&gt;Auf dem Modell: größte Sehnenabweichung %9, größte Winkelabweichung %10″ (Toleranzen %11, %12″). Laufzeit %13 s bei den programmierten Vorschüben; berechnet in %14 s.&lt;br&gt;%15%16&lt;br&gt;%17</translation>
        </message>
        <message>
            <source> %1 points could not be evaluated.</source>
            <translation> %1 Punkte konnten nicht ausgewertet werden.</translation>
        </message>
        <message>
            <source>Written %1.</source>
            <translation>%1 geschrieben.</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::CompensationPreview</name>
        <message>
            <source>canceled</source>
            <translation>abgebrochen</translation>
        </message>
        <message>
            <source>no point of the path could be evaluated</source>
            <translation>kein Punkt der Bahn konnte ausgewertet werden</translation>
        </message>
        <message>
            <source>evaluating the path</source>
            <translation>die Bahn wird ausgewertet</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::DiagnosticsModel</name>
        <message>
            <source>axis %1</source>
            <translation>Achse %1</translation>
        </message>
        <message>
            <source>Radius deviation</source>
            <translation>Radiusabweichung</translation>
        </message>
        <message>
            <source>Centre offset, first axis</source>
            <translation>Mittelpunktversatz, erste Achse</translation>
        </message>
        <message>
            <source>Centre offset, second axis</source>
            <translation>Mittelpunktversatz, zweite Achse</translation>
        </message>
        <message>
            <source>Squareness</source>
            <translation>Rechtwinkligkeit</translation>
        </message>
        <message>
            <source>Scale mismatch</source>
            <translation>Maßstabsfehler</translation>
        </message>
        <message>
            <source>Backlash, first axis</source>
            <translation>Umkehrspiel, erste Achse</translation>
        </message>
        <message>
            <source>Backlash, second axis</source>
            <translation>Umkehrspiel, zweite Achse</translation>
        </message>
        <message>
            <source>Servo mismatch</source>
            <translation>Servo-Fehlanpassung (Nachlauf)</translation>
        </message>
        <message>
            <source>Residual of the axis fit on S (rms)</source>
            <translation>Restfehler der Achsanpassung auf S (rms)</translation>
        </message>
        <message>
            <source>Residual of the axis fit on D (rms)</source>
            <translation>Restfehler der Achsanpassung auf D (rms)</translation>
        </message>
        <message>
            <source>Backlash of %1</source>
            <translation>Umkehrspiel von %1</translation>
        </message>
        <message>
            <source>Servo lag of %1 (relative)</source>
            <translation>Schleppfehler von %1 (relativ)</translation>
        </message>
        <message>
            <source>Cyclic error of %1</source>
            <translation>Zyklischer Fehler von %1</translation>
        </message>
        <message>
            <source>µm</source>
            <translation>µm</translation>
        </message>
        <message>
            <source>µm/m</source>
            <translation>µm/m</translation>
        </message>
        <message>
            <source>ms</source>
            <translation>ms</translation>
        </message>
        <message>
            <source>″</source>
            <translation>″</translation>
        </message>
        <message>
            <source>not diagnosed</source>
            <translation>nicht diagnostiziert</translation>
        </message>
        <message>
            <source>%1 µm</source>
            <translation>%1 µm</translation>
        </message>
        <message>
            <source>—</source>
            <translation>—</translation>
        </message>
        <message>
            <source>%1 ± %2 %3</source>
            <translation>%1 ± %2 %3</translation>
        </message>
        <message>
            <source>%1 ± %2</source>
            <translation>%1 ± %2</translation>
        </message>
        <message>
            <source>no cyclic error term: only the screw-driven actuators d1, d2, d3 (in actuator mode) have one</source>
            <translation>kein zyklischer Fehlerterm: nur die Spindelantriebe d1, d2, d3 (im Antriebsmodus) haben einen</translation>
        </message>
        <message>
            <source>%1 (%2)</source>
            <translation>%1 (%2)</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>Radius dev.</source>
            <translation>Radiusabw.</translation>
        </message>
        <message>
            <source>Centre offset 1</source>
            <translation>Mittelpunkt 1</translation>
        </message>
        <message>
            <source>Centre offset 2</source>
            <translation>Mittelpunkt 2</translation>
        </message>
        <message>
            <source>Scale</source>
            <translation>Maßstab</translation>
        </message>
        <message>
            <source>Backlash 1</source>
            <translation>Umkehrspiel 1</translation>
        </message>
        <message>
            <source>Backlash 2</source>
            <translation>Umkehrspiel 2</translation>
        </message>
        <message>
            <source>Servo</source>
            <translation>Servo</translation>
        </message>
        <message>
            <source>Fit rms S</source>
            <translation>Rest rms S</translation>
        </message>
        <message>
            <source>Fit rms D</source>
            <translation>Rest rms D</translation>
        </message>
        <message>
            <source>Backlash %1</source>
            <translation>Umkehrspiel %1</translation>
        </message>
        <message>
            <source>Lag %1</source>
            <translation>Schleppf. %1</translation>
        </message>
        <message>
            <source>Cyclic %1</source>
            <translation>Zyklisch %1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ForeignTraceDialog</name>
        <message>
            <source>Import another instrument's trace</source>
            <translation>Messschrieb eines anderen Messgeräts importieren</translation>
        </message>
        <message>
            <source>comma</source>
            <translation>Komma</translation>
        </message>
        <message>
            <source>semicolon</source>
            <translation>Semikolon</translation>
        </message>
        <message>
            <source>tab</source>
            <translation>Tabulator</translation>
        </message>
        <message>
            <source>blanks</source>
            <translation>Leerzeichen</translation>
        </message>
        <message>
            <source>decimal comma (1,5)</source>
            <translation>Dezimalkomma (1,5)</translation>
        </message>
        <message>
            <source>Delimiter:</source>
            <translation>Trennzeichen:</translation>
        </message>
        <message>
            <source>Header lines to skip:</source>
            <translation>Zu überspringende Kopfzeilen:</translation>
        </message>
        <message>
            <source>angle (°)</source>
            <translation>Winkel (°)</translation>
        </message>
        <message>
            <source>time (s)</source>
            <translation>Zeit (s)</translation>
        </message>
        <message>
            <source>column</source>
            <translation>Spalte</translation>
        </message>
        <message>
            <source>Position:</source>
            <translation>Position:</translation>
        </message>
        <message>
            <source>not given</source>
            <translation>nicht angegeben</translation>
        </message>
        <message>
            <source>start angle</source>
            <translation>Startwinkel</translation>
        </message>
        <message>
            <source>Feed:</source>
            <translation>Vorschub:</translation>
        </message>
        <message>
            <source>inch</source>
            <translation>Zoll</translation>
        </message>
        <message>
            <source>Deviation:</source>
            <translation>Abweichung:</translation>
        </message>
        <message>
            <source>by file</source>
            <translation>je Datei</translation>
        </message>
        <message>
            <source>ccw</source>
            <translation>GUZS</translation>
        </message>
        <message>
            <source>cw</source>
            <translation>UZS</translation>
        </message>
        <message>
            <source>ccw =</source>
            <translation>GUZS =</translation>
        </message>
        <message>
            <source>cw =</source>
            <translation>UZS =</translation>
        </message>
        <message>
            <source>whole file:</source>
            <translation>ganze Datei:</translation>
        </message>
        <message>
            <source>Direction:</source>
            <translation>Richtung:</translation>
        </message>
        <message>
            <source>plane</source>
            <translation>Ebene</translation>
        </message>
        <message>
            <source>Nominal radius:</source>
            <translation>Nennradius:</translation>
        </message>
        <message>
            <source>Line</source>
            <translation>Zeile</translation>
        </message>
        <message>
            <source>Angle (°)</source>
            <translation>Winkel (°)</translation>
        </message>
        <message>
            <source>Deviation (µm)</source>
            <translation>Abweichung (µm)</translation>
        </message>
        <message>
            <source>Direction</source>
            <translation>Richtung</translation>
        </message>
        <message>
            <source>The mapping cannot be used: %1</source>
            <translation>Die Zuordnung ist nicht verwendbar: %1</translation>
        </message>
        <message>
            <source>A previewed row does not parse: %1</source>
            <translation>Eine Zeile der Vorschau ist nicht lesbar: %1</translation>
        </message>
        <message>
            <source>No rows after the skipped header lines.</source>
            <translation>Keine Zeilen nach den übersprungenen Kopfzeilen.</translation>
        </message>
        <message numerus="yes">
            <source>The first %n row(s) parse.</source>
            <translation>
                <numerusform>%n Zeile ist lesbar.</numerusform>
                <numerusform>Die ersten %n Zeilen sind lesbar.</numerusform>
            </translation>
        </message>
        <message>
            <source>optional: the file of the other direction (same layout)</source>
            <translation>optional: die Datei der anderen Richtung (gleiches Format)</translation>
        </message>
        <message>
            <source>Browse…</source>
            <translation>Durchsuchen…</translation>
        </message>
        <message>
            <source>Other direction:</source>
            <translation>Andere Richtung:</translation>
        </message>
        <message>
            <source>The other direction's file</source>
            <translation>Die Datei der anderen Richtung</translation>
        </message>
        <message>
            <source>Text files (*.txt *.csv *.dat *.tsv);;All files (*)</source>
            <translation>Textdateien (*.txt *.csv *.dat *.tsv);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>The other direction's file is the file itself.</source>
            <translation>Die Datei der anderen Richtung ist die Datei selbst.</translation>
        </message>
        <message>
            <source>The other direction's file %1 does not exist.</source>
            <translation>Die Datei der anderen Richtung %1 existiert nicht.</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::HelpBrowser</name>
        <message>
            <source>HybridCal help</source>
            <translation>HybridCal-Hilfe</translation>
        </message>
        <message>
            <source>&amp;Back</source>
            <translation>&amp;Zurück</translation>
        </message>
        <message>
            <source>&amp;Contents</source>
            <translation>&amp;Inhalt</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::HistoryPage</name>
        <message>
            <source>When</source>
            <translation>Wann</translation>
        </message>
        <message>
            <source>Record</source>
            <translation>Datensatz</translation>
        </message>
        <message>
            <source>Session %1</source>
            <translation>Sitzung %1</translation>
        </message>
        <message>
            <source>Calibration %1</source>
            <translation>Kalibrierung %1</translation>
        </message>
        <message>
            <source>Circular test %1</source>
            <translation>Kreisformtest %1</translation>
        </message>
        <message>
            <source>Summary</source>
            <translation>Zusammenfassung</translation>
        </message>
        <message>
            <source>Backlash per axis</source>
            <translation>Umkehrspiel je Achse</translation>
        </message>
        <message>
            <source>Servo lag per axis</source>
            <translation>Schleppverzug je Achse</translation>
        </message>
        <message>
            <source>Cyclic error per actuator</source>
            <translation>Zyklischer Fehler je Antrieb</translation>
        </message>
        <message>
            <source>Plane: squareness, servo mismatch</source>
            <translation>Ebene: Rechtwinkligkeit, Servo-Fehlanpassung</translation>
        </message>
        <message>
            <source>ISO 230-4 figure (µm)</source>
            <translation>Kennwert nach ISO 230-4 (µm)</translation>
        </message>
        <message>
            <source>Machine:</source>
            <translation>Maschine:</translation>
        </message>
        <message>
            <source>The machine's history cannot be read: %1</source>
            <translation>Die Historie der Maschine lässt sich nicht lesen: %1</translation>
        </message>
        <message>
            <source>poses: %1, %2</source>
            <translation>Posen: %1, %2</translation>
        </message>
        <message>
            <source>, operator %1</source>
            <translation>, Bediener %1</translation>
        </message>
        <message>
            <source>of session %1: rank %2 + %3, residuals %4 and %5 RMS</source>
            <translation>der Sitzung %1: Rang %2 + %3, Residuen %4 und %5 RMS</translation>
        </message>
        <message>
            <source>%1%2: G %3, G(b) %4, H %5</source>
            <translation>%1%2: G %3, G(b) %4, H %5</translation>
        </message>
        <message>
            <source>after compensation</source>
            <translation>nach der Kompensation</translation>
        </message>
        <message>
            <source>before compensation</source>
            <translation>vor der Kompensation</translation>
        </message>
        <message>
            <source> (calibration %1)</source>
            <translation> (Kalibrierung %1)</translation>
        </message>
        <message>
            <source>Choose a machine profile to see its history.</source>
            <translation>Wählen Sie ein Maschinenprofil, um seine Historie zu sehen.</translation>
        </message>
        <message>
            <source>Nothing stored for this machine yet: import or simulate a session, calibrate it and store its circular tests.</source>
            <translation>Für diese Maschine ist noch nichts gespeichert: Sitzung importieren oder simulieren, kalibrieren und ihre Kreisformtests speichern.</translation>
        </message>
        <message>
            <source>Sessions: %1, calibrations: %2, circular tests: %3. Hollow marks: before compensation; filled: after.</source>
            <translation>Sitzungen: %1, Kalibrierungen: %2, Kreisformtests: %3. Hohle Marken: vor der Kompensation; gefüllte: danach.</translation>
        </message>
        <message>
            <source> after</source>
            <translation> danach</translation>
        </message>
        <message>
            <source> before</source>
            <translation> davor</translation>
        </message>
        <message>
            <source>%1 limit</source>
            <translation>Grenzwert %1</translation>
        </message>
        <message>
            <source>backlash (µm; arcsec for angles)</source>
            <translation>Umkehrspiel (µm; Winkelsekunden bei Winkeln)</translation>
        </message>
        <message>
            <source>backlash %1</source>
            <translation>Umkehrspiel %1</translation>
        </message>
        <message>
            <source>relative servo lag (ms)</source>
            <translation>relativer Schleppverzug (ms)</translation>
        </message>
        <message>
            <source>lag %1</source>
            <translation>Verzug %1</translation>
        </message>
        <message>
            <source>cyclic error (µm)</source>
            <translation>zyklischer Fehler (µm)</translation>
        </message>
        <message>
            <source>cyclic %1</source>
            <translation>zyklisch %1</translation>
        </message>
        <message>
            <source>squareness (µm/m), servo mismatch (µm)</source>
            <translation>Rechtwinkligkeit (µm/m), Servo-Fehlanpassung (µm)</translation>
        </message>
        <message>
            <source>squareness</source>
            <translation>Rechtwinkligkeit</translation>
        </message>
        <message>
            <source>servo mismatch</source>
            <translation>Servo-Fehlanpassung</translation>
        </message>
        <message>
            <source>cyclic limit</source>
            <translation>Grenzwert zyklisch</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::IdentifyPage</name>
        <message>
            <source>Identify</source>
            <translation>Identifizieren</translation>
        </message>
        <message>
            <source>Stage 1 identifies the serial chain and the ball-bar centre, stage 2 the legs. The solver runs in the background; you can cancel at any time.</source>
            <translation>Stufe 1 identifiziert die serielle Kette und den Kugelstab-Mittelpunkt, Stufe 2 die Beine. Der Solver läuft im Hintergrund; Sie können jederzeit abbrechen.</translation>
        </message>
        <message>
            <source>Waiting to start.</source>
            <translation>Wartet auf den Start.</translation>
        </message>
        <message>
            <source>&amp;Cancel solve</source>
            <translation>Berechnung &amp;abbrechen</translation>
        </message>
        <message>
            <source>&amp;Solve again</source>
            <translation>&amp;Neu berechnen</translation>
        </message>
        <message>
            <source>Cost ½Σr² (µm²)</source>
            <translation>Zielfunktion ½Σr² (µm²)</translation>
        </message>
        <message>
            <source>Stage 1: serial chain and centre</source>
            <translation>Stufe 1: serielle Kette und Mittelpunkt</translation>
        </message>
        <message>
            <source>Stage 2: legs</source>
            <translation>Stufe 2: Beine</translation>
        </message>
        <message>
            <source>Cancelling…</source>
            <translation>Wird abgebrochen…</translation>
        </message>
        <message>
            <source>Stage %1 · iteration %2 · cost %3 µm²</source>
            <translation>Stufe %1 · Iteration %2 · Zielfunktion %3 µm²</translation>
        </message>
        <message>
            <source>Done: %1</source>
            <translation>Fertig: %1</translation>
        </message>
        <message>
            <source>Cancelled. Press “Solve again” to restart.</source>
            <translation>Abgebrochen. Klicken Sie auf „Neu berechnen“, um erneut zu starten.</translation>
        </message>
        <message>
            <source>The solve failed: %1</source>
            <translation>Die Berechnung ist fehlgeschlagen: %1</translation>
        </message>
        <message>
            <source>Solving %1 measurements…</source>
            <translation>%1 Messungen werden ausgewertet…</translation>
        </message>
        <message>
            <source>Not a result: %1. The review page shows the fit and offers the refit.</source>
            <translation>Kein Ergebnis: %1. Die Prüfseite zeigt die Anpassung und bietet die neue Anpassung an.</translation>
        </message>
        <message>
            <source>Failed: %1</source>
            <translation>Fehlgeschlagen: %1</translation>
        </message>
        <message>
            <source>Solving %1 of %2 measurements (left out: %3)…</source>
            <translation>%1 von %2 Messungen werden gelöst (ausgelassen: %3)…</translation>
        </message>
        <message>
            <source>Iteration (stage 1, then stage 2)</source>
            <translation>Iteration (Stufe 1, dann Stufe 2)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ImportDialog</name>
        <message>
            <source>Import measurement session</source>
            <translation>Messsitzung importieren</translation>
        </message>
        <message>
            <source>Import circular-test trace</source>
            <translation>Kreisformtest-Messschrieb importieren</translation>
        </message>
        <message>
            <source>Store the session “%1”.</source>
            <translation>Die Sitzung „%1“ speichern.</translation>
        </message>
        <message>
            <source>Store the circular test “%1”.</source>
            <translation>Den Kreisformtest „%1“ speichern.</translation>
        </message>
        <message>
            <source>Measured on the &amp;machine:</source>
            <translation>Gemessen an der &amp;Maschine:</translation>
        </message>
        <message>
            <source>as the file says</source>
            <translation>wie in der Datei</translation>
        </message>
        <message>
            <source>&amp;Operator:</source>
            <translation>&amp;Bediener:</translation>
        </message>
        <message>
            <source>&lt;b&gt;This file is already stored&lt;/b&gt; (the same SHA-256) as session %1. Open the stored session, or import it once more?</source>
            <translation>&lt;b&gt;Diese Datei ist bereits gespeichert&lt;/b&gt; (gleiche SHA-256) als Sitzung %1. Die gespeicherte Sitzung öffnen oder die Datei noch einmal importieren?</translation>
        </message>
        <message>
            <source>&lt;b&gt;This file is already stored&lt;/b&gt; (the same SHA-256) as circular test %1. Open the stored test, or import it once more?</source>
            <translation>&lt;b&gt;Diese Datei ist bereits gespeichert&lt;/b&gt; (gleiche SHA-256) als Kreisformtest %1. Den gespeicherten Test öffnen oder die Datei noch einmal importieren?</translation>
        </message>
        <message>
            <source>&amp;Import</source>
            <translation>&amp;Importieren</translation>
        </message>
        <message>
            <source>&amp;Import again</source>
            <translation>Erneut &amp;importieren</translation>
        </message>
        <message>
            <source>&amp;Open the stored session</source>
            <translation>Gespeicherte Sitzung ö&amp;ffnen</translation>
        </message>
        <message>
            <source>&amp;Open the stored test</source>
            <translation>Gespeicherten Test ö&amp;ffnen</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::MainWindow</name>
        <message>
            <source>HybridCal — calibration workstation</source>
            <translation>HybridCal — Kalibrierarbeitsplatz</translation>
        </message>
        <message>
            <source>HybridCal</source>
            <translation>HybridCal</translation>
        </message>
        <message>
            <source>Machine profiles</source>
            <translation>Maschinenprofile</translation>
        </message>
        <message>
            <source>Sessions</source>
            <translation>Sitzungen</translation>
        </message>
        <message>
            <source>Calibrations</source>
            <translation>Kalibrierungen</translation>
        </message>
        <message>
            <source>Circular tests</source>
            <translation>Kreisformtests</translation>
        </message>
        <message>
            <source>Cancel import</source>
            <translation>Import abbrechen</translation>
        </message>
        <message>
            <source>Stop the running import before it stores anything</source>
            <translation>Den laufenden Import anhalten, bevor er etwas speichert</translation>
        </message>
        <message>
            <source>Trace shown but not stored: select a machine profile to store imported traces</source>
            <translation>Messschrieb angezeigt, aber nicht gespeichert: Wählen Sie ein Maschinenprofil, um importierte Messschriebe zu speichern</translation>
        </message>
        <message>
            <source>&amp;File</source>
            <translation>&amp;Datei</translation>
        </message>
        <message>
            <source>&amp;New database…</source>
            <translation>&amp;Neue Datenbank…</translation>
        </message>
        <message>
            <source>&amp;Open database…</source>
            <translation>Datenbank ö&amp;ffnen…</translation>
        </message>
        <message>
            <source>Connect to &amp;PostgreSQL…</source>
            <translation>Mit &amp;PostgreSQL verbinden…</translation>
        </message>
        <message>
            <source>&amp;Import session…</source>
            <translation>Sitzung &amp;importieren…</translation>
        </message>
        <message>
            <source>Import circular-test &amp;trace…</source>
            <translation>Kreisformtest-&amp;Messschrieb importieren…</translation>
        </message>
        <message>
            <source>&amp;Quit</source>
            <translation>&amp;Beenden</translation>
        </message>
        <message>
            <source>&amp;Calibration</source>
            <translation>&amp;Kalibrierung</translation>
        </message>
        <message>
            <source>&amp;Guided calibration…</source>
            <translation>&amp;Geführte Kalibrierung…</translation>
        </message>
        <message>
            <source>Set up, plan, measure, identify, verify and save a calibration step by step</source>
            <translation>Eine Kalibrierung Schritt für Schritt einrichten, planen, messen, identifizieren, verifizieren und speichern</translation>
        </message>
        <message>
            <source>&amp;Reload</source>
            <translation>Neu &amp;laden</translation>
        </message>
        <message>
            <source>&amp;View</source>
            <translation>&amp;Ansicht</translation>
        </message>
        <message>
            <source>Machine &amp;profiles</source>
            <translation>Maschinen&amp;profile</translation>
        </message>
        <message>
            <source>&amp;Sessions</source>
            <translation>&amp;Sitzungen</translation>
        </message>
        <message>
            <source>&amp;Calibrations</source>
            <translation>&amp;Kalibrierungen</translation>
        </message>
        <message>
            <source>Circular &amp;tests</source>
            <translation>Kreisform&amp;tests</translation>
        </message>
        <message>
            <source>&amp;Settings</source>
            <translation>&amp;Einstellungen</translation>
        </message>
        <message>
            <source>&amp;Language</source>
            <translation>&amp;Sprache</translation>
        </message>
        <message>
            <source>As the &amp;system</source>
            <translation>&amp;Systemsprache</translation>
        </message>
        <message>
            <source>The language changes when HybridCal starts again.</source>
            <translation>Die Sprache wechselt beim nächsten Start von HybridCal.</translation>
        </message>
        <message>
            <source>&amp;Help</source>
            <translation>&amp;Hilfe</translation>
        </message>
        <message>
            <source>HybridCal &amp;help</source>
            <translation>HybridCal-&amp;Hilfe</translation>
        </message>
        <message>
            <source>&amp;About HybridCal</source>
            <translation>&amp;Über HybridCal</translation>
        </message>
        <message>
            <source>About HybridCal</source>
            <translation>Über HybridCal</translation>
        </message>
        <message>
            <source>&lt;b&gt;HybridCal %1&lt;/b&gt;&lt;br&gt;Ball-bar calibration of a 5-axis hybrid machine tool (3-DOF parallel arm, 2-DOF wrist), verified by ISO 230-4 circular tests.</source>
            <translation>&lt;b&gt;HybridCal %1&lt;/b&gt;&lt;br&gt;Kugelstab-Kalibrierung einer 5-achsigen hybridkinematischen Werkzeugmaschine (Parallelarm mit 3 Freiheitsgraden, Handgelenk mit 2 Freiheitsgraden), verifiziert durch Kreisformtests nach ISO 230-4.</translation>
        </message>
        <message>
            <source>Main</source>
            <translation>Hauptwerkzeugleiste</translation>
        </message>
        <message>
            <source>An import into %1 is still running; open another database when it has finished.</source>
            <translation>Ein Import in %1 läuft noch; öffnen Sie eine andere Datenbank, wenn er abgeschlossen ist.</translation>
        </message>
        <message>
            <source>Cannot open the database %1: %2</source>
            <translation>Die Datenbank %1 kann nicht geöffnet werden: %2</translation>
        </message>
        <message>
            <source>Database: %1</source>
            <translation>Datenbank: %1</translation>
        </message>
        <message>
            <source>Opened %1</source>
            <translation>%1 geöffnet</translation>
        </message>
        <message>
            <source>Open a database first (File → Open database).</source>
            <translation>Öffnen Sie zuerst eine Datenbank (Datei → Datenbank öffnen).</translation>
        </message>
        <message>
            <source>New database</source>
            <translation>Neue Datenbank</translation>
        </message>
        <message>
            <source>SQLite databases (*.sqlite *.db)</source>
            <translation>SQLite-Datenbanken (*.sqlite *.db)</translation>
        </message>
        <message>
            <source>%1 exists. Open it instead of creating a new one?</source>
            <translation>%1 existiert bereits. Diese Datei öffnen, statt eine neue anzulegen?</translation>
        </message>
        <message>
            <source>Open database</source>
            <translation>Datenbank öffnen</translation>
        </message>
        <message>
            <source>SQLite databases (*.sqlite *.db);;All files (*)</source>
            <translation>SQLite-Datenbanken (*.sqlite *.db);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Connect to PostgreSQL</source>
            <translation>Mit PostgreSQL verbinden</translation>
        </message>
        <message>
            <source>Server URL (postgresql://user@host:port/name):</source>
            <translation>Server-URL (postgresql://benutzer@host:port/datenbank):</translation>
        </message>
        <message>
            <source>“%1” is not a postgresql:// URL.</source>
            <translation>„%1“ ist keine postgresql://-URL.</translation>
        </message>
        <message>
            <source>Create or select a machine profile first.</source>
            <translation>Legen Sie zuerst ein Maschinenprofil an oder wählen Sie eines aus.</translation>
        </message>
        <message>
            <source>Import measurement session</source>
            <translation>Messsitzung importieren</translation>
        </message>
        <message>
            <source>Session files (*.csv);;All files (*)</source>
            <translation>Sitzungsdateien (*.csv);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>No database is open.</source>
            <translation>Es ist keine Datenbank geöffnet.</translation>
        </message>
        <message>
            <source>An import is still running; wait for it to finish.</source>
            <translation>Ein Import läuft noch; warten Sie, bis er abgeschlossen ist.</translation>
        </message>
        <message>
            <source>Importing %1…</source>
            <translation>%1 wird importiert…</translation>
        </message>
        <message>
            <source>Imported %1 poses from %2</source>
            <translation>%1 Posen aus %2 importiert</translation>
        </message>
        <message>
            <source>Imported circular test %1 (%2 samples)</source>
            <translation>Kreisformtest %1 importiert (%2 Messpunkte)</translation>
        </message>
        <message>
            <source>Import refused; nothing was stored</source>
            <translation>Import abgelehnt; es wurde nichts gespeichert</translation>
        </message>
        <message>
            <source>Import canceled; nothing was stored</source>
            <translation>Import abgebrochen; es wurde nichts gespeichert</translation>
        </message>
        <message>
            <source>Import circular-test trace</source>
            <translation>Kreisformtest-Messschrieb importieren</translation>
        </message>
        <message>
            <source>Trace files (*.csv);;All files (*)</source>
            <translation>Messschrieb-Dateien (*.csv);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Import a trace from another instr&amp;ument…</source>
            <translation>Messschrieb eines anderen Mess&amp;geräts importieren…</translation>
        </message>
        <message>
            <source>Import a trace from another instrument</source>
            <translation>Messschrieb eines anderen Messgeräts importieren</translation>
        </message>
        <message>
            <source>Text files (*.txt *.csv *.dat *.tsv);;All files (*)</source>
            <translation>Textdateien (*.txt *.csv *.dat *.tsv);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Machine history</source>
            <translation>Maschinenhistorie</translation>
        </message>
        <message>
            <source>Machine &amp;history</source>
            <translation>Maschinenhist&amp;orie</translation>
        </message>
        <message>
            <source>Session %1 cannot be calibrated: %2</source>
            <translation>Sitzung %1 kann nicht kalibriert werden: %2</translation>
        </message>
        <message>
            <source>%1 cannot be read: %2</source>
            <translation>%1 kann nicht gelesen werden: %2</translation>
        </message>
        <message>
            <source>Opened the stored session %1: the file was not imported again</source>
            <translation>Gespeicherte Sitzung %1 geöffnet: die Datei wurde nicht erneut importiert</translation>
        </message>
        <message>
            <source>Opened the stored circular test %1: the file was not imported again</source>
            <translation>Gespeicherter Kreisformtest %1 geöffnet: die Datei wurde nicht erneut importiert</translation>
        </message>
        <message>
            <source>Calibration %1 cannot be opened in the wizard: %2</source>
            <translation>Kalibrierung %1 kann nicht im Assistenten geöffnet werden: %2</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ManualLengthsPanel</name>
        <message>
            <source>no length</source>
            <translation>keine Länge</translation>
        </message>
        <message>
            <source>“%1” is not a number</source>
            <translation>„%1“ ist keine Zahl</translation>
        </message>
        <message>
            <source>%1 mm is outside the ball-bar's range (%2 ± %3 mm)</source>
            <translation>%1 mm liegt außerhalb des Messbereichs des Kugelstabs (%2 ± %3 mm)</translation>
        </message>
        <message>
            <source>nothing to paste</source>
            <translation>nichts zum Einfügen</translation>
        </message>
        <message>
            <source>“%1” is not a pose of the plan (1 to %2)</source>
            <translation>„%1“ ist keine Pose des Plans (1 bis %2)</translation>
        </message>
        <message>
            <source>%1 cells; give the length, or the pose and the length</source>
            <translation>%1 Zellen; geben Sie die Länge an, oder die Pose und die Länge</translation>
        </message>
        <message>
            <source>the plan has only %1 poses</source>
            <translation>der Plan hat nur %1 Posen</translation>
        </message>
        <message>
            <source>Without logging: measure the plan's poses one by one and type the ball-bar lengths (mm), or paste them from a spreadsheet (one row per pose: the length, or the pose number and the length; tab or semicolon separated).</source>
            <translation>Ohne Aufzeichnung: Messen Sie die Posen des Plans nacheinander und tippen Sie die Kugelstablängen (mm) ein, oder fügen Sie sie aus einer Tabellenkalkulation ein (eine Zeile je Pose: die Länge, oder die Posennummer und die Länge; durch Tabulator oder Semikolon getrennt).</translation>
        </message>
        <message>
            <source>Pose</source>
            <translation>Pose</translation>
        </message>
        <message>
            <source>d1 (mm)</source>
            <translation>d1 (mm)</translation>
        </message>
        <message>
            <source>d2 (mm)</source>
            <translation>d2 (mm)</translation>
        </message>
        <message>
            <source>d3 (mm)</source>
            <translation>d3 (mm)</translation>
        </message>
        <message>
            <source>θ4 (°)</source>
            <translation>θ4 (°)</translation>
        </message>
        <message>
            <source>θ5 (°)</source>
            <translation>θ5 (°)</translation>
        </message>
        <message>
            <source>Length (mm)</source>
            <translation>Länge (mm)</translation>
        </message>
        <message>
            <source>&amp;Paste</source>
            <translation>&amp;Einfügen</translation>
        </message>
        <message>
            <source>Use these &amp;lengths</source>
            <translation>Diese &amp;Längen verwenden</translation>
        </message>
        <message numerus="yes">
            <source>%n pose(s) taken.</source>
            <translation>
                <numerusform>%n Pose übernommen.</numerusform>
                <numerusform>%n Posen übernommen.</numerusform>
            </translation>
        </message>
        <message>
            <source>Go back and compute a plan first.</source>
            <translation>Gehen Sie zurück und berechnen Sie zuerst einen Messplan.</translation>
        </message>
        <message>
            <source>Pose %1, length: %2</source>
            <translation>Pose %1, Länge: %2</translation>
        </message>
        <message>
            <source>Nothing was pasted: row %1, column %2 of the pasted cells: %3</source>
            <translation>Nichts wurde eingefügt: Zeile %1, Spalte %2 der eingefügten Zellen: %3</translation>
        </message>
        <message numerus="yes">
            <source>%n length(s) pasted.</source>
            <translation>
                <numerusform>%n Länge eingefügt.</numerusform>
                <numerusform>%n Längen eingefügt.</numerusform>
            </translation>
        </message>
        <message>
            <source>manual entry</source>
            <translation>manuelle Eingabe</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ParameterDetermination</name>
        <message>
            <source>poorly determined: 1σ above %1 %2</source>
            <translation>schlecht bestimmt: 1σ über %1 %2</translation>
        </message>
        <message>
            <source>arcsec</source>
            <translation>Bogensekunden</translation>
        </message>
        <message>
            <source>µm</source>
            <translation>µm</translation>
        </message>
        <message>
            <source>poorly determined: |estimate| &lt; 2σ</source>
            <translation>schlecht bestimmt: |Schätzwert| &lt; 2σ</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::PlanPage</name>
        <message>
            <source>Measurement plan</source>
            <translation>Messplan</translation>
        </message>
        <message>
            <source>Where the tool ball goes around the centre ball. More spread gives better observability.</source>
            <translation>Wo die Werkzeugkugel rund um die Mittelpunktkugel angefahren wird. Mehr Streuung ergibt eine bessere Beobachtbarkeit.</translation>
        </message>
        <message>
            <source>&amp;Paper's hemisphere plan</source>
            <translation>&amp;Halbkugelplan der Veröffentlichung</translation>
        </message>
        <message>
            <source>&amp;Optimal (D-optimal) plan</source>
            <translation>&amp;Optimaler Plan (D-optimal)</translation>
        </message>
        <message>
            <source>Poses:</source>
            <translation>Posen:</translation>
        </message>
        <message>
            <source>Tilt limit:</source>
            <translation>Neigungsgrenze:</translation>
        </message>
        <message>
            <source> °</source>
            <translation> °</translation>
        </message>
        <message>
            <source>&amp;Update plan</source>
            <translation>Plan &amp;aktualisieren</translation>
        </message>
        <message>
            <source>x (mm)</source>
            <translation>x (mm)</translation>
        </message>
        <message>
            <source>y (mm)</source>
            <translation>y (mm)</translation>
        </message>
        <message>
            <source>z (mm)</source>
            <translation>z (mm)</translation>
        </message>
        <message>
            <source>Top view (XY)</source>
            <translation>Draufsicht (XY)</translation>
        </message>
        <message>
            <source>Side view (XZ)</source>
            <translation>Seitenansicht (XZ)</translation>
        </message>
        <message>
            <source>&lt;span style='color:#b00020'&gt;%1&lt;/span&gt;</source>
            <translation>&lt;span style='color:#b00020'&gt;%1&lt;/span&gt;</translation>
        </message>
        <message>
            <source>Computing the plan…</source>
            <translation>Messplan wird berechnet…</translation>
        </message>
        <message>
            <source>&lt;span style='color:#b00020'&gt;No plan: %1&lt;/span&gt;</source>
            <translation>&lt;span style='color:#b00020'&gt;Kein Messplan: %1&lt;/span&gt;</translation>
        </message>
        <message>
            <source>%1 poses, all within the strokes and the wrist limit (reachable). Stage-1 rank %2 of %7. Observability: O1 = %3, O2 = %4, O3 = %5, O4 = %6 (larger is better).</source>
            <translation>%1 Posen, alle innerhalb der Hübe und der Handgelenkgrenze (erreichbar). Rang in Stufe 1: %2 von %7. Beobachtbarkeit: O1 = %3, O2 = %4, O3 = %5, O4 = %6 (größer ist besser).</translation>
        </message>
        <message>
            <source>Computing the optimal plan…</source>
            <translation>Der optimale Messplan wird berechnet…</translation>
        </message>
        <message>
            <source>Predicting the accuracy after calibration…</source>
            <translation>Die Genauigkeit nach der Kalibrierung wird vorhergesagt…</translation>
        </message>
        <message>
            <source>Predicted after calibrating with this plan (default circular test, ±%1 µm ball-bar): G median %2 µm, 95 % of machines within %3 µm.</source>
            <translation>Vorhergesagt nach Kalibrierung mit diesem Messplan (Standard-Kreisformtest, Kugelstab ±%1 µm): G Median %2 µm, 95 % der Maschinen innerhalb %3 µm.</translation>
        </message>
        <message>
            <source>&lt;span style='color:#b00020'&gt;No prediction: %1&lt;/span&gt;</source>
            <translation>&lt;span style='color:#b00020'&gt;Keine Vorhersage: %1&lt;/span&gt;</translation>
        </message>
        <message>
            <source>&amp;Task plan (for the circular test)</source>
            <translation>Auf&amp;gabenplan (für den Kreisformtest)</translation>
        </message>
        <message>
            <source>Poses chosen to minimise the predicted error of the default circular test after calibration</source>
            <translation>Posen so gewählt, dass der vorhergesagte Fehler des Standard-Kreisformtests nach der Kalibrierung möglichst klein ist</translation>
        </message>
        <message>
            <source>Computing the task plan…</source>
            <translation>Aufgabenplan wird berechnet…</translation>
        </message>
        <message>
            <source>Computing the task plan for comparison…</source>
            <translation>Aufgabenplan zum Vergleich wird berechnet…</translation>
        </message>
        <message>
            <source>Computing the D-optimal plan for comparison…</source>
            <translation>D-optimaler Plan zum Vergleich wird berechnet…</translation>
        </message>
        <message>
            <source>For comparison, the task plan of as many poses: G median %1 µm, 95 % of machines within %2 µm.</source>
            <translation>Zum Vergleich der Aufgabenplan mit gleich vielen Posen: G im Median %1 µm, 95 % der Maschinen innerhalb %2 µm.</translation>
        </message>
        <message>
            <source>For comparison, the D-optimal plan of as many poses: G median %1 µm, 95 % of machines within %2 µm.</source>
            <translation>Zum Vergleich der D-optimale Plan mit gleich vielen Posen: G im Median %1 µm, 95 % der Maschinen innerhalb %2 µm.</translation>
        </message>
        <message>
            <source>&lt;span style='color:#b00020'&gt;No comparison: %1&lt;/span&gt;</source>
            <translation>&lt;span style='color:#b00020'&gt;Kein Vergleich: %1&lt;/span&gt;</translation>
        </message>
        <message>
            <source>Kept: %1 bars: %2 mm (predicted 95 % within %3 µm; the %4 mm bar alone: %5 µm). The program stops for each bar change.</source>
            <translation>Gewählt: %1 Stäbe: %2 mm (vorhergesagt 95 % innerhalb %3 µm; der %4-mm-Stab allein: %5 µm). Das Programm hält bei jedem Stabwechsel an.</translation>
        </message>
        <message>
            <source>Kept: the %1 mm bar alone predicts better (95 % within %2 µm; across %3 mm: %4 µm).</source>
            <translation>Gewählt: der %1-mm-Stab allein sagt ein besseres Ergebnis voraus (95 % innerhalb %2 µm; über %3 mm: %4 µm).</translation>
        </message>
        <message>
            <source>Use the profile's ba&amp;rs</source>
            <translation>&amp;Stäbe des Profils verwenden</translation>
        </message>
        <message>
            <source>The profile lists one bar; add its other bars in the profile editor to plan across them</source>
            <translation>Das Profil nennt einen Stab; tragen Sie die weiteren Stäbe im Profileditor ein, um über sie zu planen</translation>
        </message>
        <message>
            <source>Let the plan use the profile's bars (%1 mm) where that predicts a better result than one bar alone</source>
            <translation>Den Plan die Stäbe des Profils (%1 mm) verwenden lassen, wo das ein besseres Ergebnis vorhersagt als ein Stab allein</translation>
        </message>
        <message>
            <source>The paper's plan lies on one sphere; choose the optimal or the task plan to use the bars (%1 mm)</source>
            <translation>Der Plan der Veröffentlichung liegt auf einer Kugel; wählen Sie den optimalen oder den Aufgabenplan, um die Stäbe (%1 mm) zu verwenden</translation>
        </message>
        <message>
            <source>%1 mm bar</source>
            <translation>%1-mm-Stab</translation>
        </message>
        <message>
            <source>poses</source>
            <translation>Posen</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::PolarDeviationPlot</name>
        <message>
            <source>Radial deviation</source>
            <translation>Radialabweichung</translation>
        </message>
        <message>
            <source>CW</source>
            <translation>UZS</translation>
        </message>
        <message>
            <source>CCW</source>
            <translation>GUZS</translation>
        </message>
        <message>
            <source>Nominal circle</source>
            <translation>Nennkreis</translation>
        </message>
        <message>
            <source>No trace loaded</source>
            <translation>Kein Messschrieb geladen</translation>
        </message>
        <message>
            <source>Scale %1 µm/div (radial ticks in µm)
bold circle: nominal R %2 mm about the instrument centre</source>
            <translation>Maßstab %1 µm/Teilung (radiale Teilstriche in µm)
fetter Kreis: Nennradius R %2 mm um den Mittelpunkt des Messgeräts</translation>
        </message>
        <message>
            <source>Scale %1 µm/div (radial ticks in µm)
bold circle: each direction's least-squares circle
(centre and radius removed), R %2 mm nominal</source>
            <translation>Maßstab %1 µm/Teilung (radiale Teilstriche in µm)
fetter Kreis: Ausgleichskreis jeder Richtung
(Mittelpunkt und Radius entfernt), R %2 mm nominal</translation>
        </message>
        <message>
            <source>the image could not be encoded</source>
            <translation>das Bild konnte nicht kodiert werden</translation>
        </message>
        <message>
            <source>beyond the scale (drawn at the rim)</source>
            <translation>außerhalb der Skala (am Rand gezeichnet)</translation>
        </message>
        <message>
            <source>One sample beyond the ±%1 µm scale (%2 µm), drawn at the rim as ×: choose a larger scale</source>
            <translation>Ein Messwert außerhalb der Skala ±%1 µm (%2 µm), am Rand als × gezeichnet: wählen Sie eine größere Skala</translation>
        </message>
        <message numerus="yes">
            <source>%n samples beyond the ±%1 µm scale (up to %2 µm), drawn at the rim as ×: choose a larger scale</source>
            <translation>
                <numerusform>%n Messwert außerhalb der Skala ±%1 µm (bis %2 µm), am Rand als × gezeichnet: wählen Sie eine größere Skala</numerusform>
                <numerusform>%n Messwerte außerhalb der Skala ±%1 µm (bis %2 µm), am Rand als × gezeichnet: wählen Sie eine größere Skala</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ProfileEditor</name>
        <message>
            <source>e.g. Prototype, cell 3</source>
            <translation>z. B. Prototyp, Zelle 3</translation>
        </message>
        <message>
            <source>&amp;Name:</source>
            <translation>&amp;Name:</translation>
        </message>
        <message>
            <source>&lt;b&gt;Geometry (paper Table 3)&lt;/b&gt;</source>
            <translation>&lt;b&gt;Geometrie (Veröffentlichung, Tabelle 3)&lt;/b&gt;</translation>
        </message>
        <message>
            <source>Base radius r_a:</source>
            <translation>Basisradius r_a:</translation>
        </message>
        <message>
            <source>Radius of the base joints a_i</source>
            <translation>Radius der Basisgelenke a_i</translation>
        </message>
        <message>
            <source>Platform radius r_b:</source>
            <translation>Plattformradius r_b:</translation>
        </message>
        <message>
            <source>Radius of the platform joints b_i</source>
            <translation>Radius der Plattformgelenke b_i</translation>
        </message>
        <message>
            <source>L0:</source>
            <translation>L0:</translation>
        </message>
        <message>
            <source>Central U joint to platform centre</source>
            <translation>Mittleres Kardangelenk bis Plattformmittelpunkt</translation>
        </message>
        <message>
            <source>L1:</source>
            <translation>L1:</translation>
        </message>
        <message>
            <source>Platform centre to wrist centre</source>
            <translation>Plattformmittelpunkt bis Handgelenkmittelpunkt</translation>
        </message>
        <message>
            <source>L2:</source>
            <translation>L2:</translation>
        </message>
        <message>
            <source>Wrist centre to tool tip</source>
            <translation>Handgelenkmittelpunkt bis Werkzeugspitze</translation>
        </message>
        <message>
            <source>&lt;b&gt;Strokes and limits&lt;/b&gt;</source>
            <translation>&lt;b&gt;Hübe und Grenzen&lt;/b&gt;</translation>
        </message>
        <message>
            <source>Retracted actuator length d_i0:</source>
            <translation>Eingefahrene Antriebslänge d_i0:</translation>
        </message>
        <message>
            <source>Actuator length at the reference pose</source>
            <translation>Antriebslänge in der Referenzpose</translation>
        </message>
        <message>
            <source>Stroke:</source>
            <translation>Hub:</translation>
        </message>
        <message>
            <source>Actuator travel beyond d_i0</source>
            <translation>Verfahrweg des Antriebs über d_i0 hinaus</translation>
        </message>
        <message>
            <source>Wrist limit |θ5|:</source>
            <translation>Handgelenkgrenze |θ5|:</translation>
        </message>
        <message>
            <source>Largest tilt of the wrist</source>
            <translation>Größte Neigung des Handgelenks</translation>
        </message>
        <message>
            <source> °</source>
            <translation> °</translation>
        </message>
        <message>
            <source>Reference pose:</source>
            <translation>Referenzpose:</translation>
        </message>
        <message>
            <source>&lt;b&gt;Ball-bar instrument&lt;/b&gt;</source>
            <translation>&lt;b&gt;Kugelstab-Messgerät&lt;/b&gt;</translation>
        </message>
        <message>
            <source>&amp;Model:</source>
            <translation>&amp;Modell:</translation>
        </message>
        <message>
            <source>Accuracy:</source>
            <translation>Genauigkeit:</translation>
        </message>
        <message>
            <source>± length accuracy of the bar</source>
            <translation>± Längengenauigkeit des Stabs</translation>
        </message>
        <message>
            <source> µm</source>
            <translation> µm</translation>
        </message>
        <message>
            <source>Bar lengths (mm):</source>
            <translation>Stablängen (mm):</translation>
        </message>
        <message>
            <source>N&amp;otes:</source>
            <translation>N&amp;otizen:</translation>
        </message>
        <message>
            <source>&amp;New</source>
            <translation>N&amp;eu</translation>
        </message>
        <message>
            <source>&amp;Save</source>
            <translation>&amp;Speichern</translation>
        </message>
        <message>
            <source>D&amp;uplicate</source>
            <translation>&amp;Duplizieren</translation>
        </message>
        <message>
            <source>&amp;Delete…</source>
            <translation>&amp;Löschen…</translation>
        </message>
        <message>
            <source> mm</source>
            <translation> mm</translation>
        </message>
        <message>
            <source>actuators %1–%2 mm; tool tip at (0, 0, %3) mm</source>
            <translation>Antriebe %1–%2 mm; Werkzeugspitze bei (0, 0, %3) mm</translation>
        </message>
        <message>
            <source>Give the profile a name.</source>
            <translation>Geben Sie dem Maschinenprofil einen Namen.</translation>
        </message>
        <message>
            <source>%1 must be a positive length in mm.</source>
            <translation>%1 muss eine positive Länge in mm sein.</translation>
        </message>
        <message>
            <source>The base radius r_a</source>
            <translation>Der Basisradius r_a</translation>
        </message>
        <message>
            <source>The platform radius r_b</source>
            <translation>Der Plattformradius r_b</translation>
        </message>
        <message>
            <source>L0</source>
            <translation>L0</translation>
        </message>
        <message>
            <source>L1</source>
            <translation>L1</translation>
        </message>
        <message>
            <source>L2</source>
            <translation>L2</translation>
        </message>
        <message>
            <source>The retracted actuator length</source>
            <translation>Die eingefahrene Antriebslänge</translation>
        </message>
        <message>
            <source>The stroke must be greater than 0 mm.</source>
            <translation>Der Hub muss größer als 0 mm sein.</translation>
        </message>
        <message>
            <source>The wrist limit must be between 0° and 180°.</source>
            <translation>Die Handgelenkgrenze muss zwischen 0° und 180° liegen.</translation>
        </message>
        <message>
            <source>The ball-bar accuracy must be a positive number of µm.</source>
            <translation>Die Kugelstab-Genauigkeit muss eine positive Zahl in µm sein.</translation>
        </message>
        <message>
            <source>The reference pose is not reachable: with these radii and L0 the legs measure %1 mm there, not %2 mm.</source>
            <translation>Die Referenzpose ist nicht erreichbar: Mit diesen Radien und L0 sind die Beine dort %1 mm lang, nicht %2 mm.</translation>
        </message>
        <message>
            <source>List at least one bar length in mm, e.g. 100; 150; 300.</source>
            <translation>Geben Sie mindestens eine Stablänge in mm an, z. B. 100; 150; 300.</translation>
        </message>
        <message>
            <source>Nominal bar lengths available, separated by semicolons</source>
            <translation>Verfügbare Nennlängen des Stabs, durch Semikolons getrennt</translation>
        </message>
        <message>
            <source>Bar lengths must be positive numbers in mm separated by semicolons.</source>
            <translation>Stablängen müssen positive Zahlen in mm sein, durch Semikolons getrennt.</translation>
        </message>
        <message>
            <source>Give five axis letters, for d1 d2 d3 θ4 θ5 (e.g. UVWAB).</source>
            <translation>Geben Sie fünf Achsbuchstaben an, für d1 d2 d3 θ4 θ5 (z. B. UVWAB).</translation>
        </message>
        <message>
            <source>The axis letters must be five different capital letters other than G M F P N S T O.</source>
            <translation>Die Achsbuchstaben müssen fünf verschiedene Großbuchstaben außer G M F P N S T O sein.</translation>
        </message>
        <message>
            <source>The capture code must be the instrument's M code, e.g. M100 (not M00, M01, M02 or M30).</source>
            <translation>Der Aufnahmecode muss der M-Code des Messgeräts sein, z. B. M100 (nicht M00, M01, M02 oder M30).</translation>
        </message>
        <message>
            <source>The dwell must be between 0 and 3600 s.</source>
            <translation>Die Verweilzeit muss zwischen 0 und 3600 s liegen.</translation>
        </message>
        <message>
            <source>The feed must be between 0 and 100000 mm/min.</source>
            <translation>Der Vorschub muss zwischen 0 und 100000 mm/min liegen.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Measurement programs&lt;/b&gt;</source>
            <translation>&lt;b&gt;Messprogramme&lt;/b&gt;</translation>
        </message>
        <message>
            <source>&amp;Axis letters:</source>
            <translation>&amp;Achsbuchstaben:</translation>
        </message>
        <message>
            <source>The controller's addresses of d1 d2 d3 θ4 θ5, e.g. UVWAB</source>
            <translation>Die Adressen der Steuerung für d1 d2 d3 θ4 θ5, z. B. UVWAB</translation>
        </message>
        <message>
            <source>&amp;Capture code:</source>
            <translation>Auf&amp;nahmecode:</translation>
        </message>
        <message>
            <source>The M code that makes the ball-bar record a pose, e.g. M100</source>
            <translation>Der M-Code, mit dem der Kugelstab eine Pose aufnimmt, z. B. M100</translation>
        </message>
        <message>
            <source>Dwell at each pose:</source>
            <translation>Verweilzeit je Pose:</translation>
        </message>
        <message>
            <source>G04 at each pose before the capture</source>
            <translation>G04 an jeder Pose vor der Aufnahme</translation>
        </message>
        <message>
            <source> s</source>
            <translation> s</translation>
        </message>
        <message>
            <source>Transit feed:</source>
            <translation>Vorschub zwischen den Posen:</translation>
        </message>
        <message>
            <source>Tool-tip feed between poses, with the ball-bar attached</source>
            <translation>Vorschub der Werkzeugspitze zwischen den Posen, mit angesetztem Kugelstab</translation>
        </message>
        <message>
            <source> mm/min</source>
            <translation> mm/min</translation>
        </message>
        <message>
            <source>The screw pitch must be between 0 and 1000 mm.</source>
            <translation>Die Spindelsteigung muss zwischen 0 und 1000 mm liegen.</translation>
        </message>
        <message>
            <source>&lt;b&gt;Circular-test tolerances&lt;/b&gt;</source>
            <translation>&lt;b&gt;Toleranzen des Kreisformtests&lt;/b&gt;</translation>
        </message>
        <message>
            <source>Acceptance limits of the circular test; leave a field empty for no limit.</source>
            <translation>Abnahmegrenzen des Kreisformtests; ein leeres Feld bedeutet keine Grenze.</translation>
        </message>
        <message>
            <source>Circularity G (µm):</source>
            <translation>Kreisformabweichung G (µm):</translation>
        </message>
        <message>
            <source>Largest G of either direction</source>
            <translation>Größtes G der beiden Richtungen</translation>
        </message>
        <message>
            <source>Bidirectional G(b) (µm):</source>
            <translation>Bidirektionale Abweichung G(b) (µm):</translation>
        </message>
        <message>
            <source>Largest bidirectional circularity</source>
            <translation>Größte bidirektionale Kreisformabweichung</translation>
        </message>
        <message>
            <source>Hysteresis H (µm):</source>
            <translation>Umkehrspanne H (µm):</translation>
        </message>
        <message>
            <source>Largest hysteresis between the directions</source>
            <translation>Größte Umkehrspanne zwischen den Richtungen</translation>
        </message>
        <message>
            <source>Backlash d1 d2 d3 θ4 θ5:</source>
            <translation>Umkehrspiel d1 d2 d3 θ4 θ5:</translation>
        </message>
        <message>
            <source>Largest backlash of each axis: µm for d1 d2 d3, arc seconds for θ4 θ5</source>
            <translation>Größtes Umkehrspiel jeder Achse: µm für d1 d2 d3, Bogensekunden für θ4 θ5</translation>
        </message>
        <message>
            <source>Relative lag d1 d2 d3 θ4 θ5 (ms):</source>
            <translation>Relativer Schleppfehler d1 d2 d3 θ4 θ5 (ms):</translation>
        </message>
        <message>
            <source>Largest servo lag of each axis relative to d1, either sign</source>
            <translation>Größter Schleppfehler jeder Achse relativ zu d1, gleich welches Vorzeichen</translation>
        </message>
        <message>
            <source>Cyclic error (µm):</source>
            <translation>Zyklischer Fehler (µm):</translation>
        </message>
        <message>
            <source>Largest cyclic screw error of any actuator</source>
            <translation>Größter zyklischer Spindelfehler eines Aktors</translation>
        </message>
        <message>
            <source>Actuator screw pitch:</source>
            <translation>Spindelsteigung der Aktoren:</translation>
        </message>
        <message>
            <source>Pitch P of the actuators' screws: the period of their cyclic error</source>
            <translation>Steigung P der Aktorspindeln: die Periode ihres zyklischen Fehlers</translation>
        </message>
        <message>
            <source>no limit</source>
            <translation>keine Grenze</translation>
        </message>
        <message>
            <source>A limit is one positive number, e.g. %1; leave it empty for no limit.</source>
            <translation>Eine Grenze ist eine positive Zahl, z. B. %1; leer lassen für keine Grenze.</translation>
        </message>
        <message>
            <source>&amp;Revert</source>
            <translation>&amp;Zurücksetzen</translation>
        </message>
        <message>
            <source>&amp;Cancel</source>
            <translation>Ab&amp;brechen</translation>
        </message>
        <message>
            <source>Drop the new profile; nothing is stored</source>
            <translation>Das neue Profil verwerfen; nichts wird gespeichert</translation>
        </message>
        <message>
            <source>Undo the edits: show the profile as it is stored</source>
            <translation>Die Änderungen verwerfen: das Profil so zeigen, wie es gespeichert ist</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ProfilesPage</name>
        <message>
            <source>Name</source>
            <translation>Name</translation>
        </message>
        <message>
            <source>r_a</source>
            <translation>r_a</translation>
        </message>
        <message>
            <source>r_b</source>
            <translation>r_b</translation>
        </message>
        <message>
            <source>Stroke</source>
            <translation>Hub</translation>
        </message>
        <message>
            <source>Ball-bar</source>
            <translation>Kugelstab</translation>
        </message>
        <message>
            <source>Updated</source>
            <translation>Geändert</translation>
        </message>
        <message>
            <source>Machine profiles</source>
            <translation>Maschinenprofile</translation>
        </message>
        <message>
            <source>HybridCal</source>
            <translation>HybridCal</translation>
        </message>
        <message>
            <source>Delete the machine profile “%1”? This cannot be undone.</source>
            <translation>Maschinenprofil „%1“ löschen? Dies kann nicht rückgängig gemacht werden.</translation>
        </message>
        <message>
            <source>New machine</source>
            <translation>Neue Maschine</translation>
        </message>
        <message>
            <source>No database is open.</source>
            <translation>Es ist keine Datenbank geöffnet.</translation>
        </message>
        <message>
            <source>The profile was not saved: %1</source>
            <translation>Das Maschinenprofil wurde nicht gespeichert: %1</translation>
        </message>
        <message>
            <source>Saved profile “%1”</source>
            <translation>Maschinenprofil „%1“ gespeichert</translation>
        </message>
        <message>
            <source>%1 (copy)</source>
            <translation>%1 (Kopie)</translation>
        </message>
        <message>
            <source>%1 (copy %2)</source>
            <translation>%1 (Kopie %2)</translation>
        </message>
        <message>
            <source>Duplicated as “%1”</source>
            <translation>Dupliziert als „%1“</translation>
        </message>
        <message>
            <source>Profile deleted</source>
            <translation>Maschinenprofil gelöscht</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;No machine profile yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;A profile holds the machine's nominal geometry, its ball-bar and tolerances. Press &lt;b&gt;New&lt;/b&gt; in the editor on the right to create one, or open another database (File → Open database…).&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Noch kein Maschinenprofil.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Ein Profil enthält die Nenngeometrie der Maschine, ihren Kugelstab und die Toleranzen. Drücken Sie &lt;b&gt;Neu&lt;/b&gt; im Editor rechts, um eines anzulegen, oder öffnen Sie eine andere Datenbank (Datei → Datenbank öffnen…).&lt;/p&gt;</translation>
        </message>
        <message>
            <source>&lt;b&gt;First steps:&lt;/b&gt; check the machine profile on the right (geometry, ball-bar, measurement programs) and save it; then start Calibration → Guided calibration… to plan the poses, measure or import a session and identify the machine. F1 opens the manual.</source>
            <translation>&lt;b&gt;Erste Schritte:&lt;/b&gt; prüfen Sie das Maschinenprofil rechts (Geometrie, Kugelstab, Messprogramme) und speichern Sie es; starten Sie dann Kalibrierung → Geführte Kalibrierung…, um die Posen zu planen, eine Sitzung zu messen oder zu importieren und die Maschine zu identifizieren. F1 öffnet das Handbuch.</translation>
        </message>
        <message>
            <source>The machine profile was kept.</source>
            <translation>Das Maschinenprofil wurde behalten.</translation>
        </message>
        <message>
            <source>1 session</source>
            <translation>1 Sitzung</translation>
        </message>
        <message numerus="yes">
            <source>%n sessions</source>
            <translation>
                <numerusform>%n Sitzung</numerusform>
                <numerusform>%n Sitzungen</numerusform>
            </translation>
        </message>
        <message>
            <source>1 calibration</source>
            <translation>1 Kalibrierung</translation>
        </message>
        <message numerus="yes">
            <source>%n calibrations</source>
            <translation>
                <numerusform>%n Kalibrierung</numerusform>
                <numerusform>%n Kalibrierungen</numerusform>
            </translation>
        </message>
        <message>
            <source>1 circular test</source>
            <translation>1 Kreisformtest</translation>
        </message>
        <message numerus="yes">
            <source>%n circular tests</source>
            <translation>
                <numerusform>%n Kreisformtest</numerusform>
                <numerusform>%n Kreisformtests</numerusform>
            </translation>
        </message>
        <message>
            <source>Delete the machine profile “%1” and everything measured with it: %2, %3 and %4? This cannot be undone.</source>
            <translation>Das Maschinenprofil „%1“ und alles damit Gemessene löschen: %2, %3 und %4? Das kann nicht rückgängig gemacht werden.</translation>
        </message>
        <message>
            <source>Kept the machine profile “%1”.</source>
            <translation>Das Maschinenprofil „%1“ wurde behalten.</translation>
        </message>
        <message>
            <source>The machine profile “%1” has changes that are not saved. Save them?</source>
            <translation>Das Maschinenprofil „%1“ hat Änderungen, die nicht gespeichert sind. Speichern?</translation>
        </message>
        <message>
            <source>The profile cannot be saved as it is: correct the fields marked in red, or discard the changes.</source>
            <translation>Das Profil kann so nicht gespeichert werden: korrigieren Sie die rot markierten Felder oder verwerfen Sie die Änderungen.</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::RecordBrowser</name>
        <message>
            <source>Records</source>
            <translation>Datensätze</translation>
        </message>
        <message>
            <source>Filter (any column)…</source>
            <translation>Filter (beliebige Spalte)…</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>%1: %2 of %3</source>
            <translation>%1: %2 von %3</translation>
        </message>
        <message>
            <source>Only the records of this machine</source>
            <translation>Nur die Datensätze dieser Maschine</translation>
        </message>
        <message>
            <source>From</source>
            <translation>Von</translation>
        </message>
        <message>
            <source>Only the records of these days</source>
            <translation>Nur die Datensätze dieser Tage</translation>
        </message>
        <message>
            <source>to</source>
            <translation>bis</translation>
        </message>
        <message>
            <source>All machines</source>
            <translation>Alle Maschinen</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::RecordingPlot</name>
        <message>
            <source>Machine time (s)</source>
            <translation>Maschinenzeit (s)</translation>
        </message>
        <message>
            <source>Ball-bar deviation (µm)</source>
            <translation>Abweichung des Kugelstabs (µm)</translation>
        </message>
        <message>
            <source>Load the machine log and the ball-bar log to see them here.</source>
            <translation>Laden Sie das Maschinenprotokoll und das Kugelstab-Protokoll, um sie hier zu sehen.</translation>
        </message>
        <message>
            <source>Clock offset %1 s (ball-bar − machine, estimated from the recordings)</source>
            <translation>Uhrenversatz %1 s (Kugelstab − Maschine, aus den Aufzeichnungen geschätzt)</translation>
        </message>
        <message>
            <source>Clock offset %1 s (ball-bar − machine, as given)</source>
            <translation>Uhrenversatz %1 s (Kugelstab − Maschine, wie angegeben)</translation>
        </message>
        <message>
            <source>noisy bar</source>
            <translation>Stab unruhig</translation>
        </message>
        <message>
            <source>no bar readings</source>
            <translation>keine Stabmesswerte</translation>
        </message>
        <message>
            <source>no planned pose</source>
            <translation>keine geplante Pose</translation>
        </message>
        <message>
            <source>too short</source>
            <translation>zu kurz</translation>
        </message>
        <message>
            <source>excluded</source>
            <translation>ausgeschlossen</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::RecordingsPanel</name>
        <message>
            <source>excluded by the operator</source>
            <translation>vom Bediener ausgeschlossen</translation>
        </message>
        <message>
            <source>&amp;Export the program…</source>
            <translation>Programm &amp;exportieren…</translation>
        </message>
        <message>
            <source>Write the plan as an axis program for the machine, with the operator's pose sheet next to it.</source>
            <translation>Den Plan als Achsprogramm für die Maschine schreiben, mit der Posenliste für den Bediener daneben.</translation>
        </message>
        <message>
            <source>Run the program on the machine with the ball-bar attached, then load the two recordings.</source>
            <translation>Lassen Sie das Programm mit angesetztem Kugelstab auf der Maschine laufen und laden Sie dann die beiden Aufzeichnungen.</translation>
        </message>
        <message>
            <source>machine log (.csv)</source>
            <translation>Maschinenprotokoll (.csv)</translation>
        </message>
        <message>
            <source>ball-bar log (.csv)</source>
            <translation>Kugelstab-Protokoll (.csv)</translation>
        </message>
        <message>
            <source>program (.nc), to match the poses</source>
            <translation>Programm (.nc), zur Zuordnung der Posen</translation>
        </message>
        <message>
            <source>…</source>
            <translation>…</translation>
        </message>
        <message>
            <source>&amp;Load recordings</source>
            <translation>Aufzeichnungen &amp;laden</translation>
        </message>
        <message>
            <source>Cancel</source>
            <translation>Abbrechen</translation>
        </message>
        <message>
            <source>The machine reading drawn on the right axis</source>
            <translation>Der Maschinenmesswert auf der rechten Achse</translation>
        </message>
        <message>
            <source>Machine log:</source>
            <translation>Maschinenprotokoll:</translation>
        </message>
        <message>
            <source>The controller's axis log</source>
            <translation>Das Achsprotokoll der Steuerung</translation>
        </message>
        <message>
            <source>Machine logs (*.csv)</source>
            <translation>Maschinenprotokolle (*.csv)</translation>
        </message>
        <message>
            <source>Ball-bar log:</source>
            <translation>Kugelstab-Protokoll:</translation>
        </message>
        <message>
            <source>The ball-bar's stream</source>
            <translation>Der Datenstrom des Kugelstabs</translation>
        </message>
        <message>
            <source>Ball-bar logs (*.csv)</source>
            <translation>Kugelstab-Protokolle (*.csv)</translation>
        </message>
        <message>
            <source>Program:</source>
            <translation>Programm:</translation>
        </message>
        <message>
            <source>The program that was run (matches the dwells to the poses)</source>
            <translation>Das gelaufene Programm (ordnet die Verweilzeiten den Posen zu)</translation>
        </message>
        <message>
            <source>Programs (*.nc *.ngc *.txt);;All files (*)</source>
            <translation>Programme (*.nc *.ngc *.txt);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>Plot:</source>
            <translation>Diagramm:</translation>
        </message>
        <message>
            <source>Use</source>
            <translation>Verwenden</translation>
        </message>
        <message>
            <source>Dwell</source>
            <translation>Verweilzeit</translation>
        </message>
        <message>
            <source>Start (s)</source>
            <translation>Beginn (s)</translation>
        </message>
        <message>
            <source>End (s)</source>
            <translation>Ende (s)</translation>
        </message>
        <message>
            <source>Pose</source>
            <translation>Pose</translation>
        </message>
        <message>
            <source>Length (mm)</source>
            <translation>Länge (mm)</translation>
        </message>
        <message>
            <source>Std (µm)</source>
            <translation>Std.-Abw. (µm)</translation>
        </message>
        <message>
            <source>Samples</source>
            <translation>Messpunkte</translation>
        </message>
        <message>
            <source>Status</source>
            <translation>Status</translation>
        </message>
        <message>
            <source>Use this &amp;session</source>
            <translation>Diese Sit&amp;zung verwenden</translation>
        </message>
        <message>
            <source>Export the measurement program</source>
            <translation>Messprogramm exportieren</translation>
        </message>
        <message>
            <source>Programs (*.nc)</source>
            <translation>Programme (*.nc)</translation>
        </message>
        <message>
            <source>Go back and compute a plan first.</source>
            <translation>Gehen Sie zurück und berechnen Sie zuerst einen Messplan.</translation>
        </message>
        <message>
            <source>%1 written (%2 poses, %3 min), pose sheet %4.</source>
            <translation>%1 geschrieben (%2 Posen, %3 min), Posenliste %4.</translation>
        </message>
        <message>
            <source>Nothing was written: %1</source>
            <translation>Nichts wurde geschrieben: %1</translation>
        </message>
        <message>
            <source>Writing %1…</source>
            <translation>%1 wird geschrieben…</translation>
        </message>
        <message>
            <source>Choose the machine log and the ball-bar log first.</source>
            <translation>Wählen Sie zuerst das Maschinenprotokoll und das Kugelstab-Protokoll.</translation>
        </message>
        <message>
            <source>The recordings were not assembled: %1</source>
            <translation>Die Aufzeichnungen wurden nicht zusammengestellt: %1</translation>
        </message>
        <message>
            <source>Loading cancelled; nothing was assembled.</source>
            <translation>Laden abgebrochen; es wurde nichts zusammengestellt.</translation>
        </message>
        <message>
            <source>Reading the recordings…</source>
            <translation>Die Aufzeichnungen werden gelesen…</translation>
        </message>
        <message>
            <source>measurement %1</source>
            <translation>Messung %1</translation>
        </message>
        <message>
            <source>left out: %1</source>
            <translation>weggelassen: %1</translation>
        </message>
        <message>
            <source>measurement %1, %2</source>
            <translation>Messung %1, %2</translation>
        </message>
        <message numerus="yes">
            <source>%n dwell(s) found</source>
            <translation>
                <numerusform>%n Verweilzeit gefunden</numerusform>
                <numerusform>%n Verweilzeiten gefunden</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n measurement(s)</source>
            <translation>
                <numerusform>%n Messung</numerusform>
                <numerusform>%n Messungen</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n excluded by you</source>
            <translation>
                <numerusform>%n von Ihnen ausgeschlossen</numerusform>
                <numerusform>%n von Ihnen ausgeschlossen</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n left out</source>
            <translation>
                <numerusform>%n weggelassen</numerusform>
                <numerusform>%n weggelassen</numerusform>
            </translation>
        </message>
        <message>
            <source>poses not measured: %1</source>
            <translation>nicht gemessene Posen: %1</translation>
        </message>
        <message>
            <source>clock offset %1 s</source>
            <translation>Uhrenversatz %1 s</translation>
        </message>
        <message>
            <source>Load the recordings first.</source>
            <translation>Laden Sie zuerst die Aufzeichnungen.</translation>
        </message>
        <message>
            <source>%1 measurements are used; the identification needs at least %2.</source>
            <translation>%1 Messungen werden verwendet; die Identifikation braucht mindestens %2.</translation>
        </message>
        <message numerus="yes">
            <source>It runs on %1 bars in this order: %2 mm, with %n bar change(s), two operator stops (M00) each; the time includes the changes' rapids, not the stops.</source>
            <translation>
                <numerusform>Es läuft auf %1 Stäben in dieser Reihenfolge: %2 mm, mit %n Stabwechsel zu je zwei Bedienerhalten (M00); die Zeit enthält die Eilgänge der Wechsel, nicht die Halte.</numerusform>
                <numerusform>Es läuft auf %1 Stäben in dieser Reihenfolge: %2 mm, mit %n Stabwechseln zu je zwei Bedienerhalten (M00); die Zeit enthält die Eilgänge der Wechsel, nicht die Halte.</numerusform>
            </translation>
        </message>
        <message>
            <source>Run the program on the machine with the ball-bar attached, then load the machine log and the ball-bar log (one per bar when the program changes bars).</source>
            <translation>Lassen Sie das Programm mit angesetztem Kugelstab auf der Maschine laufen und laden Sie dann das Maschinenprotokoll und das Kugelstab-Protokoll (eines je Stab, wenn das Programm die Stäbe wechselt).</translation>
        </message>
        <message>
            <source>The ball-bar logs in the order the program ran them: one per bar of a program on several bars</source>
            <translation>Die Kugelstab-Protokolle in der Reihenfolge, in der das Programm sie durchlief: eines je Stab bei einem Programm über mehrere Stäbe</translation>
        </message>
        <message>
            <source>Add…</source>
            <translation>Hinzufügen…</translation>
        </message>
        <message>
            <source>Add ball-bar logs after the ones listed</source>
            <translation>Kugelstab-Protokolle nach den aufgeführten hinzufügen</translation>
        </message>
        <message>
            <source>Remove</source>
            <translation>Entfernen</translation>
        </message>
        <message>
            <source>Remove the selected ball-bar log</source>
            <translation>Das ausgewählte Kugelstab-Protokoll entfernen</translation>
        </message>
        <message>
            <source>Up</source>
            <translation>Nach oben</translation>
        </message>
        <message>
            <source>Run the selected log earlier</source>
            <translation>Das ausgewählte Protokoll früher einordnen</translation>
        </message>
        <message>
            <source>Down</source>
            <translation>Nach unten</translation>
        </message>
        <message>
            <source>Run the selected log later</source>
            <translation>Das ausgewählte Protokoll später einordnen</translation>
        </message>
        <message>
            <source>Ball-bar logs:</source>
            <translation>Kugelstab-Protokolle:</translation>
        </message>
        <message>
            <source>The ball-bar's streams, in the order the program ran them</source>
            <translation>Die Datenströme des Kugelstabs, in der Reihenfolge, in der das Programm sie durchlief</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ReportLayout</name>
        <message>
            <source>page %1 of %2</source>
            <translation>Seite %1 von %2</translation>
        </message>
        <message>
            <source>page %1</source>
            <translation>Seite %1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ReportPlots</name>
        <message>
            <source>Measurement (session row)</source>
            <translation>Messung (Sitzungszeile)</translation>
        </message>
        <message>
            <source>Stage-1 residual (µm)</source>
            <translation>Residuum Stufe 1 (µm)</translation>
        </message>
        <message>
            <source>bar length</source>
            <translation>Stablänge</translation>
        </message>
        <message>
            <source>outlier</source>
            <translation>Ausreißer</translation>
        </message>
        <message>
            <source>Stage-2 residual (µm)</source>
            <translation>Residuum Stufe 2 (µm)</translation>
        </message>
        <message>
            <source>d%1</source>
            <translation>d%1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::ReviewPage</name>
        <message>
            <source>Review the result</source>
            <translation>Ergebnis prüfen</translation>
        </message>
        <message>
            <source>Estimates with their 1σ uncertainty, what the data can and cannot determine, and the fit per measurement.</source>
            <translation>Schätzwerte mit ihrer 1σ-Unsicherheit, was die Daten bestimmen können und was nicht, und die Anpassung je Messung.</translation>
        </message>
        <message>
            <source>Stage</source>
            <translation>Stufe</translation>
        </message>
        <message>
            <source>Parameter</source>
            <translation>Parameter</translation>
        </message>
        <message>
            <source>Estimate ± 1σ</source>
            <translation>Schätzwert ± 1σ</translation>
        </message>
        <message>
            <source>Meaning</source>
            <translation>Bedeutung</translation>
        </message>
        <message>
            <source>residual</source>
            <translation>Residuum</translation>
        </message>
        <message>
            <source>outlier</source>
            <translation>Ausreißer</translation>
        </message>
        <message>
            <source>Measurement</source>
            <translation>Messung</translation>
        </message>
        <message>
            <source>Stage-1 residual (µm)</source>
            <translation>Residuum Stufe 1 (µm)</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;Stage %1&lt;/b&gt;: rank %2 of %3 parameters from %4 measurements; residual %5 µm RMS; %6 after %7 iterations.&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Stufe %1&lt;/b&gt;: Rang %2 von %3 Parametern aus %4 Messungen; Residuum %5 µm RMS; %6 nach %7 Iterationen.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>&lt;p style='color:#b00020'&gt;Outliers (residual above %1 σ̂): measurements %2. Check the bar seating at these poses.&lt;/p&gt;</source>
            <translation>&lt;p style='color:#b00020'&gt;Ausreißer (Residuum über %1 σ̂): Messungen %2. Prüfen Sie den Sitz des Stabs in diesen Posen.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>This fit is not a result: %1.</source>
            <translation>Diese Anpassung ist kein Ergebnis: %1.</translation>
        </message>
        <message>
            <source>Refit without pose %1</source>
            <translation>Ohne Pose %1 neu anpassen</translation>
        </message>
        <message>
            <source>Refit without poses %1</source>
            <translation>Ohne Posen %1 neu anpassen</translation>
        </message>
        <message>
            <source>&lt;p&gt;Left out of the fit at your request: poses %1.&lt;/p&gt;</source>
            <translation>&lt;p&gt;Auf Ihren Wunsch aus der Anpassung ausgelassen: Posen %1.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>Determined</source>
            <translation>Bestimmt</translation>
        </message>
        <message>
            <source>well</source>
            <translation>gut</translation>
        </message>
        <message>
            <source>d%1</source>
            <translation>d%1</translation>
        </message>
        <message>
            <source>Stage-2 residual (µm)</source>
            <translation>Residuum Stufe 2 (µm)</translation>
        </message>
        <message>
            <source>&lt;p&gt;One combination cannot be identified from this data:&lt;/p&gt;&lt;ol&gt;</source>
            <translation>&lt;p&gt;Eine Kombination ist aus diesen Daten nicht identifizierbar:&lt;/p&gt;&lt;ol&gt;</translation>
        </message>
        <message numerus="yes">
            <source>&lt;p&gt;%n combinations cannot be identified from this data:&lt;/p&gt;&lt;ol&gt;</source>
            <translation>
                <numerusform>&lt;p&gt;%n Kombination ist aus diesen Daten nicht identifizierbar:&lt;/p&gt;&lt;ol&gt;</numerusform>
                <numerusform>&lt;p&gt;%n Kombinationen sind aus diesen Daten nicht identifizierbar:&lt;/p&gt;&lt;ol&gt;</numerusform>
            </translation>
        </message>
        <message>
            <source>&lt;p style='color:#b00020'&gt;One estimate is poorly determined (|estimate| &amp;lt; 2σ, or 1σ above the limit): %1. Add poses or measure with another centre to determine it.&lt;/p&gt;</source>
            <translation>&lt;p style='color:#b00020'&gt;Ein Schätzwert ist schlecht bestimmt (|Schätzwert| &amp;lt; 2σ oder 1σ über der Grenze): %1. Fügen Sie Posen hinzu oder messen Sie mit einem weiteren Mittelpunkt, um ihn zu bestimmen.&lt;/p&gt;</translation>
        </message>
        <message numerus="yes">
            <source>&lt;p style='color:#b00020'&gt;%n estimates are poorly determined (|estimate| &amp;lt; 2σ, or 1σ above the limit): %1. Add poses or measure with another centre to determine them.&lt;/p&gt;</source>
            <translation>
                <numerusform>&lt;p style='color:#b00020'&gt;%n Schätzwert ist schlecht bestimmt (|Schätzwert| &amp;lt; 2σ oder 1σ über der Grenze): %1. Fügen Sie Posen hinzu oder messen Sie mit einem weiteren Mittelpunkt, um ihn zu bestimmen.&lt;/p&gt;</numerusform>
                <numerusform>&lt;p style='color:#b00020'&gt;%n Schätzwerte sind schlecht bestimmt (|Schätzwert| &amp;lt; 2σ oder 1σ über der Grenze): %1. Fügen Sie Posen hinzu oder messen Sie mit einem weiteren Mittelpunkt, um sie zu bestimmen.&lt;/p&gt;</numerusform>
            </translation>
        </message>
    </context>
    <context>
        <name>hc::ui::SavePage</name>
        <message>
            <source>Save and export</source>
            <translation>Speichern und exportieren</translation>
        </message>
        <message>
            <source>Store the session and its calibration in the database, write the parameter file and the PDF report.</source>
            <translation>Sitzung und Kalibrierung in der Datenbank speichern, Parameterdatei und PDF-Bericht schreiben.</translation>
        </message>
        <message>
            <source>Store session, calibration and circular tests in the &amp;database</source>
            <translation>Sitzung, Kalibrierung und Kreisformtests in der &amp;Datenbank speichern</translation>
        </message>
        <message>
            <source>Write the &amp;parameter file (hybridcal-params/1):</source>
            <translation>&amp;Parameterdatei schreiben (hybridcal-params/1):</translation>
        </message>
        <message>
            <source>Write the PDF &amp;report:</source>
            <translation>PDF-&amp;Bericht schreiben:</translation>
        </message>
        <message>
            <source>&amp;Save and finish</source>
            <translation>&amp;Speichern und beenden</translation>
        </message>
        <message>
            <source>No database is open: the calibration can only be written to files.</source>
            <translation>Es ist keine Datenbank geöffnet: Die Kalibrierung kann nur in Dateien geschrieben werden.</translation>
        </message>
        <message>
            <source>&lt;b&gt;To be saved&lt;/b&gt;&lt;br&gt;%1%2</source>
            <translation>&lt;b&gt;Zu speichern&lt;/b&gt;&lt;br&gt;%1%2</translation>
        </message>
        <message>
            <source>&lt;br&gt;No database is open: nothing will be stored in a database.</source>
            <translation>&lt;br&gt;Es ist keine Datenbank geöffnet: Es wird nichts in einer Datenbank gespeichert.</translation>
        </message>
        <message>
            <source>Nothing to save: the identification has not finished.</source>
            <translation>Nichts zu speichern: Die Identifikation ist nicht abgeschlossen.</translation>
        </message>
        <message>
            <source>already stored as session %1, calibration %2</source>
            <translation>bereits gespeichert als Sitzung %1, Kalibrierung %2</translation>
        </message>
        <message>
            <source>not stored in a database (none is open)</source>
            <translation>nicht in einer Datenbank gespeichert (keine geöffnet)</translation>
        </message>
        <message>
            <source>before</source>
            <translation>vorher</translation>
        </message>
        <message>
            <source>after</source>
            <translation>nachher</translation>
        </message>
        <message>
            <source>stored as session %1, calibration %2</source>
            <translation>gespeichert als Sitzung %1, Kalibrierung %2</translation>
        </message>
        <message>
            <source>Storing the session, the calibration and the circular tests…</source>
            <translation>Sitzung, Kalibrierung und Kreisformtests werden gespeichert…</translation>
        </message>
        <message>
            <source>parameters written to %1</source>
            <translation>Parameter nach %1 geschrieben</translation>
        </message>
        <message>
            <source>the PDF report needs the circular tests of the Verify page</source>
            <translation>der PDF-Bericht benötigt die Kreisformtests der Verifikationsseite</translation>
        </message>
        <message>
            <source>report written to %1</source>
            <translation>Bericht nach %1 geschrieben</translation>
        </message>
        <message>
            <source>Session of %1 poses on “%2”, centre (%3, %4, %5) mm, bar %6 mm. Stage 1: rank %7 of %8, residual %9 µm RMS. Stage 2: rank %10 of %11, residual %12 µm RMS. %13</source>
            <translation>Sitzung mit %1 Posen an „%2“, Mittelpunkt (%3, %4, %5) mm, Stab %6 mm. Stufe 1: Rang %7 von %8, Residuum %9 µm RMS. Stufe 2: Rang %10 von %11, Residuum %12 µm RMS. %13</translation>
        </message>
        <message>
            <source>&amp;Compensate a program…</source>
            <translation>Programm &amp;kompensieren…</translation>
        </message>
        <message>
            <source>Recompute a part program on the identified model</source>
            <translation>Ein Teileprogramm auf dem identifizierten Modell neu berechnen</translation>
        </message>
        <message>
            <source>calibration %1</source>
            <translation>Kalibrierung %1</translation>
        </message>
        <message>
            <source>calibration (not stored)</source>
            <translation>Kalibrierung (nicht gespeichert)</translation>
        </message>
        <message>
            <source>Operator: %1; air temperature: %2.</source>
            <translation>Bediener: %1; Lufttemperatur: %2.</translation>
        </message>
        <message>
            <source>not recorded</source>
            <translation>nicht erfasst</translation>
        </message>
        <message>
            <source>%1 °C</source>
            <translation>%1 °C</translation>
        </message>
        <message>
            <source>Parameter file</source>
            <translation>Parameterdatei</translation>
        </message>
        <message>
            <source>Parameter files (*.json);;All files (*)</source>
            <translation>Parameterdateien (*.json);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>PDF report</source>
            <translation>PDF-Bericht</translation>
        </message>
        <message>
            <source>PDF files (*.pdf);;All files (*)</source>
            <translation>PDF-Dateien (*.pdf);;Alle Dateien (*)</translation>
        </message>
        <message>
            <source>no database is open, so the session and calibration cannot be stored</source>
            <translation>keine Datenbank ist geöffnet, daher können Sitzung und Kalibrierung nicht gespeichert werden</translation>
        </message>
        <message>
            <source>the parameter file and the PDF report are the same file</source>
            <translation>Parameterdatei und PDF-Bericht sind dieselbe Datei</translation>
        </message>
        <message>
            <source>the parameter file has no name</source>
            <translation>die Parameterdatei hat keinen Namen</translation>
        </message>
        <message>
            <source>the PDF report has no name</source>
            <translation>der PDF-Bericht hat keinen Namen</translation>
        </message>
        <message>
            <source>Nothing was saved: %1</source>
            <translation>Nichts wurde gespeichert: %1</translation>
        </message>
        <message>
            <source>Browse…</source>
            <translation>Durchsuchen…</translation>
        </message>
        <message>
            <source>Choose where to write the file</source>
            <translation>Wählen Sie, wohin die Datei geschrieben wird</translation>
        </message>
        <message>
            <source>the calibration's state was not stored: %1</source>
            <translation>der Stand der Kalibrierung wurde nicht gespeichert: %1</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::SessionsPage</name>
        <message>
            <source>no</source>
            <translation>nein</translation>
        </message>
        <message>
            <source>Id</source>
            <translation>Nr.</translation>
        </message>
        <message>
            <source>Profile</source>
            <translation>Maschinenprofil</translation>
        </message>
        <message>
            <source>Created</source>
            <translation>Erstellt</translation>
        </message>
        <message>
            <source>Operator</source>
            <translation>Bediener</translation>
        </message>
        <message>
            <source>Source</source>
            <translation>Herkunft</translation>
        </message>
        <message>
            <source>Poses</source>
            <translation>Posen</translation>
        </message>
        <message>
            <source>Calibrated</source>
            <translation>Kalibriert</translation>
        </message>
        <message>
            <source>Sessions</source>
            <translation>Sitzungen</translation>
        </message>
        <message>
            <source>&lt;h3&gt;Session %1 — %2&lt;/h3&gt;</source>
            <translation>&lt;h3&gt;Sitzung %1 — %2&lt;/h3&gt;</translation>
        </message>
        <message>
            <source>&lt;p&gt;Ball-bar centre (%1, %2, %3) mm, bar %4, operator %5, %6 poses.&lt;/p&gt;</source>
            <translation>&lt;p&gt;Kugelstab-Mittelpunkt (%1, %2, %3) mm, Stab %4, Bediener %5, %6 Posen.&lt;/p&gt;</translation>
        </message>
        <message>
            <source>not recorded</source>
            <translation>nicht erfasst</translation>
        </message>
        <message>
            <source>&lt;table border=0 cellspacing=0 cellpadding=3&gt;&lt;tr&gt;&lt;th&gt;#&lt;/th&gt;&lt;th&gt;θ1 (°)&lt;/th&gt;&lt;th&gt;θ2 (°)&lt;/th&gt;&lt;th&gt;t3 (mm)&lt;/th&gt;&lt;th&gt;θ4 (°)&lt;/th&gt;&lt;th&gt;θ5 (°)&lt;/th&gt;&lt;th&gt;length (mm)&lt;/th&gt;&lt;th&gt;&lt;/th&gt;&lt;/tr&gt;</source>
            <translation>&lt;table border=0 cellspacing=0 cellpadding=3&gt;&lt;tr&gt;&lt;th&gt;#&lt;/th&gt;&lt;th&gt;θ1 (°)&lt;/th&gt;&lt;th&gt;θ2 (°)&lt;/th&gt;&lt;th&gt;t3 (mm)&lt;/th&gt;&lt;th&gt;θ4 (°)&lt;/th&gt;&lt;th&gt;θ5 (°)&lt;/th&gt;&lt;th&gt;Länge (mm)&lt;/th&gt;&lt;th&gt;&lt;/th&gt;&lt;/tr&gt;</translation>
        </message>
        <message>
            <source>excluded: %1</source>
            <translation>ausgeschlossen: %1</translation>
        </message>
        <message>
            <source>&lt;p&gt;&lt;b&gt;No measurement session yet.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;A session is the ball-bar readings of one calibration. Import one (File → Import session…) or measure one with Calibration → Guided calibration…&lt;/p&gt;</source>
            <translation>&lt;p&gt;&lt;b&gt;Noch keine Messsitzung.&lt;/b&gt;&lt;/p&gt;&lt;p&gt;Eine Sitzung sind die Kugelstab-Messwerte einer Kalibrierung. Importieren Sie eine (Datei → Sitzung importieren…) oder messen Sie eine mit Kalibrierung → Geführte Kalibrierung…&lt;/p&gt;</translation>
        </message>
        <message>
            <source>&amp;Calibrate…</source>
            <translation>&amp;Kalibrieren…</translation>
        </message>
        <message>
            <source>Identify the errors of the selected session in the guided calibration</source>
            <translation>Die Fehler der gewählten Sitzung in der geführten Kalibrierung identifizieren</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::SetupPage</name>
        <message>
            <source>Machine and set-up</source>
            <translation>Maschine und Aufbau</translation>
        </message>
        <message>
            <source>Choose the machine profile and describe how the ball-bar is mounted.</source>
            <translation>Wählen Sie das Maschinenprofil und beschreiben Sie, wie der Kugelstab aufgebaut ist.</translation>
        </message>
        <message>
            <source>Machine &amp;profile:</source>
            <translation>Maschinen&amp;profil:</translation>
        </message>
        <message>
            <source> mm</source>
            <translation> mm</translation>
        </message>
        <message>
            <source>x</source>
            <translation>x</translation>
        </message>
        <message>
            <source>y</source>
            <translation>y</translation>
        </message>
        <message>
            <source>z</source>
            <translation>z</translation>
        </message>
        <message>
            <source>Ball-bar centre (nominal):</source>
            <translation>Kugelstab-Mittelpunkt (nominal):</translation>
        </message>
        <message>
            <source>&amp;Bar length:</source>
            <translation>Stab&amp;länge:</translation>
        </message>
        <message>
            <source> µm</source>
            <translation> µm</translation>
        </message>
        <message>
            <source>Bar &amp;accuracy (±):</source>
            <translation>Stab&amp;genauigkeit (±):</translation>
        </message>
        <message>
            <source> °C</source>
            <translation> °C</translation>
        </message>
        <message>
            <source>recorded</source>
            <translation>erfasst</translation>
        </message>
        <message>
            <source>Air temperature:</source>
            <translation>Lufttemperatur:</translation>
        </message>
        <message>
            <source>&amp;Operator:</source>
            <translation>&amp;Bediener:</translation>
        </message>
        <message>
            <source>The paper's set-up: centre (0, 0, 1500) mm, a 150 mm bar (Renishaw QC10, ±0.5 µm).</source>
            <translation>Aufbau der Veröffentlichung: Mittelpunkt (0, 0, 1500) mm, Stab 150 mm (Renishaw QC10, ±0,5 µm).</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::SolverText</name>
        <message>
            <source>stage 2 (legs)</source>
            <translation>Stufe 2 (Beine)</translation>
        </message>
        <message>
            <source>stage 1 (serial chain and centre)</source>
            <translation>Stufe 1 (serielle Kette und Mittelpunkt)</translation>
        </message>
        <message>
            <source>%1 and %2</source>
            <translation>%1 und %2</translation>
        </message>
        <message>
            <source>arcsec</source>
            <translation>Bogensekunden</translation>
        </message>
        <message>
            <source>µm</source>
            <translation>µm</translation>
        </message>
        <message>
            <source>converged</source>
            <translation>konvergiert</translation>
        </message>
        <message>
            <source>iteration limit reached without convergence</source>
            <translation>Iterationsgrenze ohne Konvergenz erreicht</translation>
        </message>
        <message>
            <source>solver failure</source>
            <translation>Fehler des Solvers</translation>
        </message>
        <message>
            <source>stopped as converged</source>
            <translation>als konvergiert beendet</translation>
        </message>
        <message>
            <source>stopped without a result</source>
            <translation>ohne Ergebnis beendet</translation>
        </message>
        <message>
            <source>cancelled</source>
            <translation>abgebrochen</translation>
        </message>
        <message>
            <source>stage 1: rank %1 of %2, residual RMS %3 µm</source>
            <translation>Stufe 1: Rang %1 von %2, Residuum %3 µm RMS</translation>
        </message>
        <message>
            <source>stage 2: rank %1 of %2, residual RMS %3 µm</source>
            <translation>Stufe 2: Rang %1 von %2, Residuum %3 µm RMS</translation>
        </message>
        <message>
            <source>cancelled while looking for the inconsistent poses</source>
            <translation>abgebrochen bei der Suche nach den inkonsistenten Posen</translation>
        </message>
        <message>
            <source>cancelled during stage %1</source>
            <translation>abgebrochen in Stufe %1</translation>
        </message>
        <message>
            <source>%1 failed (%2): %3</source>
            <translation>%1 gescheitert (%2): %3</translation>
        </message>
        <message>
            <source>%1: the poses determine only %2 of the %3 parameter combinations they should (rank %2 of %4): the plan is degenerate; spread the poses over the hemisphere and vary the tool tilt</source>
            <translation>%1: Die Posen bestimmen nur %2 der %3 Parameterkombinationen, die sie bestimmen sollten (Rang %2 von %4): Der Messplan ist entartet; verteilen Sie die Posen über die Halbkugel und variieren Sie die Werkzeugneigung</translation>
        </message>
        <message>
            <source>%1: residual RMS %2 µm is far above ball-bar noise: wrong bar length, wrong centre or misread rows</source>
            <translation>%1: Das Residuum von %2 µm RMS liegt weit über dem Rauschen des Kugelstabs: falsche Stablänge, falscher Mittelpunkt oder falsch abgelesene Zeilen</translation>
        </message>
        <message>
            <source>%1: residual RMS %2 µm is far above ball-bar noise: wrong bar length, wrong centre or misread rows (suspect rows: %3)</source>
            <translation>%1: Das Residuum von %2 µm RMS liegt weit über dem Rauschen des Kugelstabs: falsche Stablänge, falscher Mittelpunkt oder falsch abgelesene Zeilen (verdächtige Zeilen: %3)</translation>
        </message>
        <message>
            <source>the fit gives %1 = %2 %3, beyond the ±%4 %3 of any kinematic error: wrong data, not a machine to compensate; check the readings, the centre and the nominal geometry</source>
            <translation>Die Anpassung ergibt %1 = %2 %3, jenseits der ±%4 %3 jedes kinematischen Fehlers: falsche Daten, keine zu kompensierende Maschine; prüfen Sie die Messwerte, den Mittelpunkt und die Nenngeometrie</translation>
        </message>
        <message>
            <source>the data do not determine %1 (1σ = %2 %3, beyond ±%4 %3): check the readings and the plan</source>
            <translation>Die Daten bestimmen %1 nicht (1σ = %2 %3, jenseits von ±%4 %3): Prüfen Sie die Messwerte und den Messplan</translation>
        </message>
        <message>
            <source>about %1 mm along %2</source>
            <translation>etwa %1 mm in %2</translation>
        </message>
        <message>
            <source>about %1 mm (by %2, %3, %4 mm along x, y, z)</source>
            <translation>etwa %1 mm (um %2, %3, %4 mm in x, y, z)</translation>
        </message>
        <message>
            <source>the nominal centre looks wrong by %1: the poses put the ball-bar centre at %2 mm, not %3 mm; correct the session's centre</source>
            <translation>Der Nenn-Mittelpunkt scheint um %1 falsch zu sein: Die Posen legen den Kugelstab-Mittelpunkt auf %2 mm, nicht auf %3 mm; korrigieren Sie den Mittelpunkt der Sitzung</translation>
        </message>
        <message>
            <source>%1 µm</source>
            <translation>%1 µm</translation>
        </message>
        <message>
            <source>%1 mm</source>
            <translation>%1 mm</translation>
        </message>
        <message>
            <source>pose %1 is inconsistent with the others by %2; remove it or check its θ1, θ2 and t3 readings</source>
            <translation>Pose %1 weicht um %2 von den übrigen ab; entfernen Sie sie oder prüfen Sie ihre Messwerte θ1, θ2 und t3</translation>
        </message>
        <message>
            <source>pose %1 is inconsistent with the others by %2 in the actuator readings; remove it or check its actuator reading d%3</source>
            <translation>Pose %1 weicht in den Antriebslängen um %2 von den übrigen ab; entfernen Sie sie oder prüfen Sie ihre Antriebslänge d%3</translation>
        </message>
        <message>
            <source>pose %1 is inconsistent with the others by %2 in the bar length; remove it or check its θ4 and θ5 readings and the bar length</source>
            <translation>Pose %1 weicht in der Stablänge um %2 von den übrigen ab; entfernen Sie sie oder prüfen Sie ihre Messwerte θ4 und θ5 und die Stablänge</translation>
        </message>
        <message>
            <source>invalid options: maximum iterations must be between 1 and 10000 (got %1)</source>
            <translation>ungültige Optionen: die Höchstzahl der Iterationen muss zwischen 1 und 10000 liegen (angegeben: %1)</translation>
        </message>
        <message>
            <source>invalid options: rank tolerance must be in (0, 1) (got %1)</source>
            <translation>ungültige Optionen: die Rangtoleranz muss in (0, 1) liegen (angegeben: %1)</translation>
        </message>
        <message>
            <source>invalid options: robust loss scale must be positive (got %1 µm)</source>
            <translation>ungültige Optionen: die Skala der robusten Verlustfunktion muss positiv sein (angegeben: %1 µm)</translation>
        </message>
        <message>
            <source>invalid options: outlier threshold must be positive</source>
            <translation>ungültige Optionen: die Ausreißerschwelle muss positiv sein</translation>
        </message>
        <message>
            <source>invalid options: length tolerance must be positive</source>
            <translation>ungültige Optionen: die Längentoleranz muss positiv sein</translation>
        </message>
        <message>
            <source>row %1 cannot be excluded: the session has rows 1 to %2</source>
            <translation>Zeile %1 kann nicht ausgelassen werden: die Sitzung hat die Zeilen 1 bis %2</translation>
        </message>
        <message>
            <source>the session has no valid nominal ball-bar centre</source>
            <translation>die Sitzung hat kein gültiges nominelles Kugelstab-Mittelpunkt</translation>
        </message>
        <message>
            <source>%1 measurements (after excluding %2) are too few: one ball-bar centre identifies 18 parameters, so at least %3 poses are needed</source>
            <translation>%1 Messungen (nach Auslassen von %2) sind zu wenige: ein Kugelstab-Mittelpunkt identifiziert 18 Parameter, daher sind mindestens %3 Posen nötig</translation>
        </message>
        <message>
            <source>%1 measurements are too few: one ball-bar centre identifies 18 parameters, so at least %2 poses are needed</source>
            <translation>%1 Messungen sind zu wenige: ein Kugelstab-Mittelpunkt identifiziert 18 Parameter, daher sind mindestens %2 Posen nötig</translation>
        </message>
        <message>
            <source>measurement %1 holds a value that is not a finite number</source>
            <translation>Messung %1 enthält einen Wert, der keine endliche Zahl ist</translation>
        </message>
        <message>
            <source>measurement %1: ball-bar length %2 mm is not positive</source>
            <translation>Messung %1: die Kugelstablänge %2 mm ist nicht positiv</translation>
        </message>
        <message>
            <source>measurement %1: encoder θ%2 reads %3°, beyond a full turn</source>
            <translation>Messung %1: der Geber θ%2 zeigt %3°, mehr als eine volle Umdrehung</translation>
        </message>
        <message>
            <source>measurement %1: central-leg reading t3 = %2 mm is not a real travel</source>
            <translation>Messung %1: der Wert des Mittelbeins t3 = %2 mm ist kein möglicher Verfahrweg</translation>
        </message>
        <message>
            <source>measurement %1: actuator d%2 reads %3 mm, not a real actuator length</source>
            <translation>Messung %1: der Antrieb d%2 zeigt %3 mm, keine mögliche Antriebslänge</translation>
        </message>
        <message>
            <source>measurement %1: ball-bar length %2 mm is %3 mm from the median length %4 mm (more than %5 mm): wrong bar or a misread</source>
            <translation>Messung %1: die Kugelstablänge %2 mm weicht um %3 mm vom Median der Längen %4 mm ab (mehr als %5 mm): falscher Stab oder ein Ablesefehler</translation>
        </message>
        <message>
            <source>measurement %1: ball-bar length %2 mm is %3 mm from the nominal bar length %4 mm (more than %5 mm): wrong bar or a misread</source>
            <translation>Messung %1: die Kugelstablänge %2 mm weicht um %3 mm von der nominellen Stablänge %4 mm ab (mehr als %5 mm): falscher Stab oder ein Ablesefehler</translation>
        </message>
        <message>
            <source>measurements %1 and %2 are the same pose (identical encoder readings)</source>
            <translation>Messungen %1 und %2 sind dieselbe Pose (gleiche Geberwerte)</translation>
        </message>
        <message>
            <source>the maximum number of iterations was reached</source>
            <translation>die Höchstzahl der Iterationen ist erreicht</translation>
        </message>
        <message>
            <source>the maximum solver time was reached</source>
            <translation>die Höchstdauer des Solvers ist erreicht</translation>
        </message>
        <message>
            <source>the cost no longer changes (function tolerance)</source>
            <translation>die Kosten ändern sich nicht mehr (Funktionstoleranz)</translation>
        </message>
        <message>
            <source>the gradient vanishes (gradient tolerance)</source>
            <translation>der Gradient verschwindet (Gradiententoleranz)</translation>
        </message>
        <message>
            <source>the steps no longer change the parameters (parameter tolerance)</source>
            <translation>die Schritte ändern die Parameter nicht mehr (Parametertoleranz)</translation>
        </message>
        <message>
            <source>the trust region shrank to its minimum radius</source>
            <translation>der Vertrauensbereich ist auf seinen kleinsten Radius geschrumpft</translation>
        </message>
        <message>
            <source>too many consecutive invalid steps</source>
            <translation>zu viele ungültige Schritte in Folge</translation>
        </message>
        <message>
            <source>the residuals or the Jacobian could not be evaluated</source>
            <translation>die Residuen oder die Jacobi-Matrix ließen sich nicht auswerten</translation>
        </message>
        <message>
            <source>the linear solver failed</source>
            <translation>der lineare Gleichungslöser ist gescheitert</translation>
        </message>
        <message>
            <source>stopped by the program</source>
            <translation>vom Programm angehalten</translation>
        </message>
        <message>
            <source>the model gives non-finite residuals for these measurements (readings outside any real pose)</source>
            <translation>das Modell liefert für diese Messungen nicht endliche Residuen (Ablesungen außerhalb jeder realen Pose)</translation>
        </message>
        <message>
            <source>the Jacobian is zero: the measurements carry no information</source>
            <translation>die Jacobi-Matrix ist null: die Messungen tragen keine Information</translation>
        </message>
        <message>
            <source>the solution gives non-finite residuals</source>
            <translation>die Lösung liefert nicht endliche Residuen</translation>
        </message>
        <message>
            <source>%1 failed (%2)</source>
            <translation>%1 gescheitert (%2)</translation>
        </message>
        <message>
            <source>%1 failed (%2; the solver reports: %3)</source>
            <translation>%1 gescheitert (%2; Meldung des Solvers: %3)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::VerdictModel</name>
        <message>
            <source>pass</source>
            <translation>bestanden</translation>
        </message>
        <message>
            <source>FAIL</source>
            <translation>NICHT BESTANDEN</translation>
        </message>
        <message>
            <source>unknown</source>
            <translation>unbekannt</translation>
        </message>
        <message>
            <source>Backlash of %1</source>
            <translation>Umkehrspiel von %1</translation>
        </message>
        <message>
            <source>Servo lag of %1 (relative)</source>
            <translation>Schleppfehler von %1 (relativ)</translation>
        </message>
        <message>
            <source>Cyclic error</source>
            <translation>Zyklischer Fehler</translation>
        </message>
        <message>
            <source>Cyclic error of %1</source>
            <translation>Zyklischer Fehler von %1</translation>
        </message>
        <message>
            <source>G(b), bidirectional</source>
            <translation>G(b), bidirektional</translation>
        </message>
        <message>
            <source>H, hysteresis</source>
            <translation>H, Umkehrspanne</translation>
        </message>
        <message>
            <source>ms</source>
            <translation>ms</translation>
        </message>
        <message>
            <source>arcsec</source>
            <translation>Bogensekunden</translation>
        </message>
        <message>
            <source>µm</source>
            <translation>µm</translation>
        </message>
        <message>
            <source>pass, margin %1</source>
            <translation>bestanden, Reserve %1</translation>
        </message>
        <message>
            <source>FAIL, %1 over</source>
            <translation>NICHT BESTANDEN, %1 darüber</translation>
        </message>
        <message>
            <source>unknown: %1</source>
            <translation>unbekannt: %1</translation>
        </message>
        <message>
            <source>pass (closest: %1, margin %2)</source>
            <translation>bestanden (am knappsten: %1, Reserve %2)</translation>
        </message>
        <message>
            <source>FAIL (%1 of %2 figures over the limit)</source>
            <translation>NICHT BESTANDEN (%1 von %2 Kennwerten über der Grenze)</translation>
        </message>
        <message>
            <source>unknown (%1 of %2 figures not seen by the test)</source>
            <translation>unbekannt (%1 von %2 Kennwerten vom Test nicht erfasst)</translation>
        </message>
        <message>
            <source>Verdict</source>
            <translation>Bewertung</translation>
        </message>
        <message>
            <source>no limit</source>
            <translation>keine Grenze</translation>
        </message>
        <message>
            <source>limit %1</source>
            <translation>Grenze %1</translation>
        </message>
        <message>
            <source>%1: %2, %3</source>
            <translation>%1: %2, %3</translation>
        </message>
        <message>
            <source>%1: %2; the test cannot tell (%3)</source>
            <translation>%1: %2; der Test kann es nicht erkennen (%3)</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::VerifyPage</name>
        <message>
            <source>Verify with circular tests</source>
            <translation>Mit Kreisformtests verifizieren</translation>
        </message>
        <message>
            <source>ISO 230-4 circular test before and after compensation, overlaid.</source>
            <translation>Kreisformtest nach ISO 230-4 vor und nach der Kompensation, überlagert.</translation>
        </message>
        <message>
            <source>Imported “%1” as the test before compensation. Import the test after compensation to compare.</source>
            <translation>„%1“ als Test vor der Kompensation importiert. Importieren Sie zum Vergleich den Test nach der Kompensation.</translation>
        </message>
        <message>
            <source>Comparing “%1” (before) with “%2” (after).</source>
            <translation>Vergleich von „%1“ (vorher) mit „%2“ (nachher).</translation>
        </message>
        <message>
            <source>Running the circular tests on the virtual prototype…</source>
            <translation>Kreisformtests am virtuellen Prototyp laufen…</translation>
        </message>
        <message>
            <source>&lt;span style='color:#b00020'&gt;%1&lt;/span&gt;</source>
            <translation>&lt;span style='color:#b00020'&gt;%1&lt;/span&gt;</translation>
        </message>
        <message>
            <source>Before</source>
            <translation>Vorher</translation>
        </message>
        <message>
            <source>After</source>
            <translation>Nachher</translation>
        </message>
        <message>
            <source>G before %1 µm, after %2 µm; largest tool-tip error after rigid alignment %3 µm → %4 µm.</source>
            <translation>G vorher %1 µm, nachher %2 µm; größter Fehler der Werkzeugspitze nach Starrkörperausrichtung %3 µm → %4 µm.</translation>
        </message>
        <message>
            <source>This session was measured on the machine. Import the circular test measured before compensation here (Import trace…), if you have it. The parameter file the controller needs is written on the next page: save the calibration, load the file, run the circular test again and import its trace; then link it on the Calibrations page (Verify with a trace…). Traces you already have can be imported here now.</source>
            <translation>Diese Sitzung wurde an der Maschine gemessen. Importieren Sie hier den Kreisformtest vor der Kompensation (Messschrieb importieren…), falls vorhanden. Die Parameterdatei für die Steuerung wird auf der nächsten Seite geschrieben: Kalibrierung speichern, Datei laden, den Kreisformtest wiederholen und seinen Messschrieb importieren; dann auf der Seite Kalibrierungen zuordnen (Mit einem Messschrieb verifizieren…). Vorhandene Messschriebe können Sie jetzt hier importieren.</translation>
        </message>
        <message>
            <source>Use a &amp;stored trace…</source>
            <translation>&amp;Gespeicherten Messschrieb verwenden…</translation>
        </message>
        <message>
            <source>A circular test already in the database, e.g. the test after compensation imported later</source>
            <translation>Ein Kreisformtest, der schon in der Datenbank ist, z. B. der später importierte Test nach der Kompensation</translation>
        </message>
        <message>
            <source>No stored circular test of this machine is free to use.</source>
            <translation>Kein gespeicherter Kreisformtest dieser Maschine ist frei verwendbar.</translation>
        </message>
        <message>
            <source>Test %1: %2</source>
            <translation>Test %1: %2</translation>
        </message>
        <message>
            <source>Use a stored trace</source>
            <translation>Gespeicherten Messschrieb verwenden</translation>
        </message>
        <message>
            <source>The stored circular test:</source>
            <translation>Der gespeicherte Kreisformtest:</translation>
        </message>
        <message>
            <source>no database is open</source>
            <translation>keine Datenbank ist geöffnet</translation>
        </message>
        <message>
            <source>circular test %1 was measured on another machine</source>
            <translation>Kreisformtest %1 wurde an einer anderen Maschine gemessen</translation>
        </message>
        <message>
            <source>circular test %1 already verifies calibration %2</source>
            <translation>Kreisformtest %1 verifiziert bereits Kalibrierung %2</translation>
        </message>
        <message>
            <source>Next links “%1” to calibration %2 as its test after compensation.</source>
            <translation>Weiter verknüpft „%1“ mit Kalibrierung %2 als ihren Test nach der Kompensation.</translation>
        </message>
        <message>
            <source>no database is open, so the after-test cannot be linked</source>
            <translation>keine Datenbank ist geöffnet, daher kann der Test danach nicht verknüpft werden</translation>
        </message>
        <message>
            <source>Calibration %1 is verified by the circular test after compensation.</source>
            <translation>Kalibrierung %1 ist durch den Kreisformtest nach der Kompensation verifiziert.</translation>
        </message>
        <message>
            <source>Calibration %1 is verified. Its circular tests are shown; a further test can be added.</source>
            <translation>Kalibrierung %1 ist verifiziert. Ihre Kreisformtests werden gezeigt; ein weiterer Test kann hinzukommen.</translation>
        </message>
        <message>
            <source>Calibration %1: import the circular test measured with its compensation loaded (Import trace…) or use a stored trace; Next links it to the calibration.</source>
            <translation>Kalibrierung %1: den mit geladener Kompensation gemessenen Kreisformtest importieren (Messschrieb importieren…) oder einen gespeicherten Messschrieb verwenden; Weiter verknüpft ihn mit der Kalibrierung.</translation>
        </message>
        <message>
            <source>Linking the circular test after compensation to calibration %1…</source>
            <translation>Der Kreisformtest nach der Kompensation wird mit Kalibrierung %1 verknüpft…</translation>
        </message>
        <message>
            <source>The after-test “%1” was not linked to calibration %2: %3</source>
            <translation>Der Test danach „%1“ wurde nicht mit Kalibrierung %2 verknüpft: %3</translation>
        </message>
        <message>
            <source>The after-test “%1” cannot be analysed, so it is not linked to calibration %2: %3</source>
            <translation>Der Test nach der Kompensation „%1“ lässt sich nicht auswerten und wird daher nicht mit Kalibrierung %2 verknüpft: %3</translation>
        </message>
    </context>
    <context>
        <name>hc::ui::WizardText</name>
        <message>
            <source>%1 and %2</source>
            <translation>%1 und %2</translation>
        </message>
        <message>
            <source>The ball-bar readings cannot tell %1 apart: moving them together as %2 changes no measured length. This combination is left at zero (minimum-norm solution); measure with another centre to determine it.</source>
            <translation>Die Kugelstab-Messwerte können %1 nicht unterscheiden: Eine gemeinsame Änderung als %2 ändert keine gemessene Länge. Diese Kombination bleibt null (Lösung minimaler Norm); messen Sie mit einem anderen Mittelpunkt, um sie zu bestimmen.</translation>
        </message>
        <message>
            <source>virtual ball-bar</source>
            <translation>virtueller Kugelstab</translation>
        </message>
    </context>
</TS>
