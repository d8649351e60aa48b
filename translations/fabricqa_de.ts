<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>DatabaseCheck</name>
    <message>
        <source>Results database is read-only</source>
        <translation>Ergebnisdatenbank ist schreibgeschützt</translation>
    </message>
    <message>
        <source>%1.

FabricQA opens it read-only: captures are disabled.</source>
        <translation>%1.

FabricQA öffnet sie schreibgeschützt: Aufnahmen sind deaktiviert.</translation>
    </message>
    <message>
        <source>Results database cannot be used</source>
        <translation>Ergebnisdatenbank kann nicht verwendet werden</translation>
    </message>
    <message>
        <source>%1

Start a new, empty database? The old file is renamed, not deleted or overwritten, so it can still be examined or recovered.</source>
        <translation>%1

Eine neue, leere Datenbank anlegen? Die alte Datei wird umbenannt, nicht gelöscht oder überschrieben, sodass sie weiterhin untersucht oder wiederhergestellt werden kann.</translation>
    </message>
    <message>
        <source>Start a new database</source>
        <translation>Neue Datenbank anlegen</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>New results database</source>
        <translation>Neue Ergebnisdatenbank</translation>
    </message>
    <message>
        <source>The old database was renamed to
%1
A new one is created at
%2</source>
        <translation>Die alte Datenbank wurde umbenannt in
%1
Eine neue wird angelegt unter
%2</translation>
    </message>
</context>
<context>
    <name>ModelSummary</name>
    <message>
        <source>no fit statistics</source>
        <translation>keine Anpassungsstatistik</translation>
    </message>
    <message>
        <source>R² %1, LOO error %2 grades</source>
        <translation>R² %1, LOO-Fehler %2 Noten</translation>
    </message>
    <message>
        <source>CV accuracy %1, within half a grade %2</source>
        <translation>KV-Genauigkeit %1, innerhalb einer halben Note %2</translation>
    </message>
    <message>
        <source>The model file has no fit statistics.</source>
        <translation>Die Modelldatei enthält keine Anpassungsstatistik.</translation>
    </message>
    <message>
        <source>Rated specimens: %1</source>
        <translation>Bewertete Proben: %1</translation>
    </message>
    <message>
        <source>R² (combined, training set): %1</source>
        <translation>R² (kombiniert, Trainingsdatensatz): %1</translation>
    </message>
    <message>
        <source>R² %1 alone: %2</source>
        <translation>R² nur %1: %2</translation>
    </message>
    <message>
        <source>Fit RMSE: %1 grades</source>
        <translation>RMSE der Anpassung: %1 Noten</translation>
    </message>
    <message>
        <source>Leave-one-out RMSE: %1 grades (largest error %2 grades)</source>
        <translation>Leave-one-out-RMSE: %1 Noten (größter Fehler %2 Noten)</translation>
    </message>
    <message>
        <source>Specimens: %1, predictions: %2</source>
        <translation>Proben: %1, Vorhersagen: %2</translation>
    </message>
    <message>
        <source>Cross-validated accuracy: %1 (SD over repeats %2)</source>
        <translation>Kreuzvalidierte Genauigkeit: %1 (SD über Wiederholungen %2)</translation>
    </message>
    <message>
        <source>Within half a grade: %1</source>
        <translation>Innerhalb einer halben Note: %1</translation>
    </message>
    <message>
        <source>Within one grade: %1</source>
        <translation>Innerhalb einer Note: %1</translation>
    </message>
    <message>
        <source>Mean absolute error: %1 grades</source>
        <translation>Mittlerer absoluter Fehler: %1 Noten</translation>
    </message>
    <message>
        <source>Confusion table (rows: visual grade, columns: predicted grade), summed over repeats:</source>
        <translation>Konfusionsmatrix (Zeilen: visuelle Note, Spalten: vorhergesagte Note), summiert über Wiederholungen:</translation>
    </message>
    <message>
        <source>Per grade (Table 5.2 layout):</source>
        <translation>Je Note (Aufbau wie Tabelle 5.2):</translation>
    </message>
    <message>
        <source>Misclassified:</source>
        <translation>Falsch klassifiziert:</translation>
    </message>
</context>
<context>
    <name>Options</name>
    <message>
        <source>worker threads for analysis jobs (default: cores - 1)</source>
        <translation>Worker-Threads für Analyseaufträge (Standard: Kerne − 1)</translation>
    </message>
    <message>
        <source>worker threads reserved for camera jobs (one per camera)</source>
        <translation>Für Kameraaufträge reservierte Worker-Threads (einer pro Kamera)</translation>
    </message>
    <message>
        <source>finished jobs kept in the history</source>
        <translation>Im Verlauf aufbewahrte abgeschlossene Aufträge</translation>
    </message>
    <message>
        <source>shortest interval between progress updates of one job, in ms</source>
        <translation>Kürzester Abstand zwischen Fortschrittsmeldungen eines Auftrags, in ms</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>cannot read %1</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
</context>
<context>
    <name>SelfTest</name>
    <message>
        <source>Self-test</source>
        <translation>Selbsttest</translation>
    </message>
    <message>
        <source>Resources folder</source>
        <translation>Ressourcenordner</translation>
    </message>
    <message>
        <source>Data folder write/read</source>
        <translation>Datenordner schreiben/lesen</translation>
    </message>
    <message>
        <source>Image codec round trip</source>
        <translation>Bildcodec-Rundlauf</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::AboutDialog</name>
    <message>
        <source>About FabricQA</source>
        <translation>Über FabricQA</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>A workstation for textile QA labs: it reconstructs a fabric specimen&apos;s surface in 3D from a calibrated stereo pair of cameras and grades wrinkling and pilling from it.</source>
        <translation>Ein Arbeitsplatz für Textilprüflabore: Er rekonstruiert die Oberfläche einer Stoffprobe dreidimensional mit einem kalibrierten Stereokamerapaar und bewertet daraus Knitterung und Pilling.</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>Bibliothek</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>&amp;Copy versions</source>
        <translation>Versionen &amp;kopieren</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibCapturePage</name>
    <message>
        <source>Show the whole target to both cameras.</source>
        <translation>Die ganze Kalibriertafel beiden Kameras zeigen.</translation>
    </message>
    <message>
        <source>Hold the target still.</source>
        <translation>Die Kalibriertafel ruhig halten.</translation>
    </message>
    <message>
        <source>Tilt the target more (up to about 40 degrees).</source>
        <translation>Die Kalibriertafel stärker neigen (bis etwa 40 Grad).</translation>
    </message>
    <message>
        <source>Bring the target closer so that it fills more of the image.</source>
        <translation>Die Kalibriertafel näher heranbringen, damit sie mehr vom Bild ausfüllt.</translation>
    </message>
    <message>
        <source>Move the target farther away.</source>
        <translation>Die Kalibriertafel weiter weg bewegen.</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the left.</source>
        <translation>Die Kalibriertafel in den nicht abgedeckten Bereich links bewegen.</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area on the right.</source>
        <translation>Die Kalibriertafel in den nicht abgedeckten Bereich rechts bewegen.</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the top.</source>
        <translation>Die Kalibriertafel in den nicht abgedeckten Bereich oben bewegen.</translation>
    </message>
    <message>
        <source>Move the target to the uncovered area at the bottom.</source>
        <translation>Die Kalibriertafel in den nicht abgedeckten Bereich unten bewegen.</translation>
    </message>
    <message>
        <source>Enough views: continue to compute the calibration.</source>
        <translation>Genügend Ansichten: weiter zur Berechnung der Kalibrierung.</translation>
    </message>
    <message>
        <source>Capture views</source>
        <translation>Ansichten aufnehmen</translation>
    </message>
    <message>
        <source>Move the target through the field of view, tilting it. A view is taken when the target is still and the view adds something; the green cells show where target points fell so far.</source>
        <translation>Die Kalibriertafel durch das Sichtfeld bewegen und dabei neigen. Eine Ansicht wird aufgenommen, wenn die Tafel ruhig ist und die Ansicht etwas Neues beiträgt; die grünen Zellen zeigen, wo bisher Tafelpunkte lagen.</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Skew</source>
        <translation>Neigung</translation>
    </message>
    <message>
        <source>Capture automatically when the target is still and the view is new</source>
        <translation>Automatisch aufnehmen, wenn die Tafel ruhig ist und die Ansicht neu ist</translation>
    </message>
    <message>
        <source>Simulated rig: move the target to its next scripted pose after each capture</source>
        <translation>Simulierter Messaufbau: Tafel nach jeder Aufnahme in die nächste vorgegebene Lage bewegen</translation>
    </message>
    <message>
        <source>Capture view</source>
        <translation>Ansicht aufnehmen</translation>
    </message>
    <message>
        <source>Next simulated pose</source>
        <translation>Nächste simulierte Lage</translation>
    </message>
    <message>
        <source>Discard all views</source>
        <translation>Alle Ansichten verwerfen</translation>
    </message>
    <message>
        <source>The capture failed: %1</source>
        <translation>Die Aufnahme ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>The simulated rig cannot hold this target: %1</source>
        <translation>Der simulierte Messaufbau kann diese Kalibriertafel nicht halten: %1</translation>
    </message>
    <message>
        <source>Live view cannot start: %1</source>
        <translation>Live-Ansicht kann nicht gestartet werden: %1</translation>
    </message>
    <message>
        <source>Right camera: %1</source>
        <translation>Rechte Kamera: %1</translation>
    </message>
    <message>
        <source>Left camera: %1</source>
        <translation>Linke Kamera: %1</translation>
    </message>
    <message>
        <source> - left: </source>
        <translation> – links: </translation>
    </message>
    <message>
        <source>, right: </source>
        <translation>, rechts: </translation>
    </message>
    <message numerus="yes">
        <source>%n point(s)</source>
        <translation>
            <numerusform>%n Punkt</numerusform>
            <numerusform>%n Punkte</numerusform>
        </translation>
    </message>
    <message>
        <source> (dropped)</source>
        <translation> (verworfen)</translation>
    </message>
    <message>
        <source>%1 was captured but the target was not found at full resolution; it will not be used.</source>
        <translation>%1 wurde aufgenommen, aber die Kalibriertafel wurde in voller Auflösung nicht gefunden; die Ansicht wird nicht verwendet.</translation>
    </message>
    <message numerus="yes">
        <source>%n usable view(s)</source>
        <translation>
            <numerusform>%n verwendbare Ansicht</numerusform>
            <numerusform>%n verwendbare Ansichten</numerusform>
        </translation>
    </message>
    <message>
        <source> - capturing...</source>
        <translation> – wird aufgenommen …</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibPreviewView</name>
    <message>
        <source>waiting for the camera...</source>
        <translation>warte auf die Kamera …</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibReviewPage</name>
    <message>
        <source>Compute and review</source>
        <translation>Berechnen und prüfen</translation>
    </message>
    <message>
        <source>Click a view&apos;s bars to leave it out (or take it back); the calibration is computed again.</source>
        <translation>Auf die Balken einer Ansicht klicken, um sie auszulassen (oder wieder aufzunehmen); die Kalibrierung wird neu berechnet.</translation>
    </message>
    <message>
        <source>Reprojection error per view (px)</source>
        <translation>Rückprojektionsfehler je Ansicht (px)</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Left camera</source>
        <translation>Linke Kamera</translation>
    </message>
    <message>
        <source>Right camera</source>
        <translation>Rechte Kamera</translation>
    </message>
    <message>
        <source>Computing: %1</source>
        <translation>Berechnung: %1</translation>
    </message>
    <message>
        <source>The calibration failed: %1</source>
        <translation>Die Kalibrierung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Computing...</source>
        <translation>Wird berechnet …</translation>
    </message>
    <message>
        <source>Computing again...</source>
        <translation>Wird neu berechnet …</translation>
    </message>
    <message numerus="yes">
        <source>Calibrated from %n view(s).</source>
        <translation>
            <numerusform>Kalibriert aus %n Ansicht.</numerusform>
            <numerusform>Kalibriert aus %n Ansichten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Rectified vertical error of the matched target points: %1 px RMS, %2 px max (the lines must run through the same features in both images).</source>
        <translation>Vertikaler Fehler der zugeordneten Tafelpunkte nach Rektifizierung: %1 px RMS, %2 px max. (die Linien müssen in beiden Bildern durch dieselben Merkmale verlaufen).</translation>
    </message>
    <message>
        <source>left</source>
        <translation>links</translation>
    </message>
    <message>
        <source>right</source>
        <translation>rechts</translation>
    </message>
    <message>
        <source>%1 (dropped)</source>
        <translation>%1 (verworfen)</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>fx (px)</source>
        <translation>fx (px)</translation>
    </message>
    <message>
        <source>fy (px)</source>
        <translation>fy (px)</translation>
    </message>
    <message>
        <source>cx (px)</source>
        <translation>cx (px)</translation>
    </message>
    <message>
        <source>cy (px)</source>
        <translation>cy (px)</translation>
    </message>
    <message>
        <source>k1</source>
        <translation>k1</translation>
    </message>
    <message>
        <source>k2</source>
        <translation>k2</translation>
    </message>
    <message>
        <source>p1</source>
        <translation>p1</translation>
    </message>
    <message>
        <source>p2</source>
        <translation>p2</translation>
    </message>
    <message>
        <source>k3</source>
        <translation>k3</translation>
    </message>
    <message>
        <source>RMS (px)</source>
        <translation>RMS (px)</translation>
    </message>
    <message>
        <source>coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <source>Stereo RMS %1 px, baseline %2 mm, model %3.</source>
        <translation>Stereo-RMS %1 px, Basisabstand %2 mm, Modell %3.</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibSavePage</name>
    <message>
        <source>Save and activate</source>
        <translation>Speichern und aktivieren</translation>
    </message>
    <message>
        <source>Saved as %1 and made the active calibration.</source>
        <translation>Als %1 gespeichert und als aktive Kalibrierung festgelegt.</translation>
    </message>
    <message>
        <source>Not saved: %1. The calibration that was active stays active.</source>
        <translation>Nicht gespeichert: %1. Die bisher aktive Kalibrierung bleibt aktiv.</translation>
    </message>
    <message>
        <source>The new calibration %1 is kept as a new version in %2. The active calibration now is %3; it stays active unless the new one is saved and reads back.</source>
        <translation>Die neue Kalibrierung %1 wird als neue Version in %2 abgelegt. Aktiv ist jetzt %3; sie bleibt aktiv, bis die neue gespeichert und erfolgreich zurückgelesen wurde.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibTargetPage</name>
    <message>
        <source>Calibration target</source>
        <translation>Kalibriertafel</translation>
    </message>
    <message>
        <source>Choose the target you will hold in front of both cameras and enter its dimensions. Print it at 100 % and check the printed ruler before use.</source>
        <translation>Wählen Sie die Tafel, die Sie vor beide Kameras halten, und geben Sie ihre Maße ein. Drucken Sie sie in 100 % und prüfen Sie vor der Verwendung das aufgedruckte Lineal.</translation>
    </message>
    <message>
        <source>Chessboard</source>
        <translation>Schachbrett</translation>
    </message>
    <message>
        <source>Symmetric circle grid</source>
        <translation>Symmetrisches Kreisraster</translation>
    </message>
    <message>
        <source>Asymmetric circle grid</source>
        <translation>Asymmetrisches Kreisraster</translation>
    </message>
    <message>
        <source>Two-plane circle target (reference)</source>
        <translation>Zwei-Ebenen-Kreistafel (Referenz)</translation>
    </message>
    <message>
        <source>ChArUco board</source>
        <translation>ChArUco-Tafel</translation>
    </message>
    <message>
        <source>0.7 x square</source>
        <translation>0,7 x Feld</translation>
    </message>
    <message>
        <source>Columns:</source>
        <translation>Spalten:</translation>
    </message>
    <message>
        <source>Rows:</source>
        <translation>Zeilen:</translation>
    </message>
    <message>
        <source>Spacing:</source>
        <translation>Abstand:</translation>
    </message>
    <message>
        <source>Circle diameter:</source>
        <translation>Kreisdurchmesser:</translation>
    </message>
    <message>
        <source>Fold offset:</source>
        <translation>Faltversatz:</translation>
    </message>
    <message>
        <source>Marker side:</source>
        <translation>Markerseitenlänge:</translation>
    </message>
    <message>
        <source>Dictionary:</source>
        <translation>Wörterbuch:</translation>
    </message>
    <message>
        <source>Target:</source>
        <translation>Tafel:</translation>
    </message>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter</translation>
    </message>
    <message>
        <source>Print target...</source>
        <translation>Tafel drucken …</translation>
    </message>
    <message>
        <source>Paper:</source>
        <translation>Papier:</translation>
    </message>
    <message>
        <source>This target cannot be used: %1</source>
        <translation>Diese Kalibriertafel kann nicht verwendet werden: %1</translation>
    </message>
    <message>
        <source>Print target</source>
        <translation>Tafel drucken</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <source>Written %1. Print it at 100 % (no fit to page) and check the ruler.</source>
        <translation>%1 geschrieben. In 100 % drucken (nicht an Seite anpassen) und das Lineal prüfen.</translation>
    </message>
    <message>
        <source>The target could not be written: %1</source>
        <translation>Die Kalibriertafel konnte nicht geschrieben werden: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CalibWizard</name>
    <message>
        <source>Calibrate the rig</source>
        <translation>Messaufbau kalibrieren</translation>
    </message>
    <message>
        <source>Calibration: capture %1</source>
        <translation>Kalibrierung: Aufnahme %1</translation>
    </message>
    <message>
        <source>Capture and detect</source>
        <translation>Aufnehmen und erkennen</translation>
    </message>
    <message numerus="yes">
        <source>Calibration: compute (%n view(s))</source>
        <translation>
            <numerusform>Kalibrierung: Berechnung (%n Ansicht)</numerusform>
            <numerusform>Kalibrierung: Berechnung (%n Ansichten)</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraPreview</name>
    <message>
        <source>Clipping: %1 % white, %2 % black - adjust the exposure</source>
        <translation>Übersteuert: %1 % Weiß, %2 % Schwarz – Belichtung anpassen</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>DISCONNECTED</source>
        <translation>GETRENNT</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>%1 | %2 x %3 | %4 fps | sharpness %5</source>
        <translation>%1 | %2 x %3 | %4 fps | Schärfe %5</translation>
    </message>
    <message>
        <source> | live view off</source>
        <translation> | Live-Ansicht aus</translation>
    </message>
    <message>
        <source>Live view is off</source>
        <translation>Live-Ansicht ist aus</translation>
    </message>
    <message>
        <source>%1 camera: %2 (%3)</source>
        <translation>%1 Kamera: %2 (%3)</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Linke</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechte</translation>
    </message>
    <message>
        <source>SIMULATED</source>
        <translation>SIMULIERT</translation>
    </message>
    <message>
        <source>Camera busy: %1</source>
        <translation>Kamera belegt: %1</translation>
    </message>
    <message>
        <source> | in focus %1 %</source>
        <translation> | scharf %1 %</translation>
    </message>
    <message>
        <source>Camera disconnected</source>
        <translation>Kamera getrennt</translation>
    </message>
    <message>
        <source>The camera stopped answering.</source>
        <translation>Die Kamera antwortet nicht mehr.</translation>
    </message>
    <message>
        <source>Check the USB cable and that the camera is switched on and awake; it is reopened automatically, live view resumes by itself.</source>
        <translation>Prüfen Sie das USB-Kabel und ob die Kamera eingeschaltet und aktiv ist; sie wird automatisch wieder geöffnet, die Live-Ansicht läuft von selbst weiter.</translation>
    </message>
    <message>
        <source>The camera cannot be opened</source>
        <translation>Die Kamera kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opening is retried every second while live view is on.</source>
        <translation>Solange die Live-Ansicht eingeschaltet ist, wird das Öffnen jede Sekunde erneut versucht.</translation>
    </message>
    <message>
        <source>Live view stopped</source>
        <translation>Live-Ansicht angehalten</translation>
    </message>
    <message>
        <source>Peaking</source>
        <translation>Peaking</translation>
    </message>
    <message>
        <source>Focus peaking: tints the edges that are in focus</source>
        <translation>Fokus-Peaking: färbt die scharfen Kanten ein</translation>
    </message>
    <message>
        <source>Peaking threshold: edges stronger than this are tinted (lower shows more)</source>
        <translation>Peaking-Schwelle: Kanten, die stärker sind, werden eingefärbt (niedriger zeigt mehr)</translation>
    </message>
    <message>
        <source>Loupe</source>
        <translation>Lupe</translation>
    </message>
    <message>
        <source>Shows live-view pixels at 1:1 or 2:1; click or hover the point to inspect</source>
        <translation>Zeigt Pixel der Live-Ansicht im Maßstab 1:1 oder 2:1; zum Untersuchen auf den Punkt klicken oder darüber fahren</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>The camera&apos;s own settings</source>
        <translation>Die eigenen Einstellungen der Kamera</translation>
    </message>
    <message>
        <source>No grid</source>
        <translation>Kein Raster</translation>
    </message>
    <message>
        <source>Thirds</source>
        <translation>Drittelraster</translation>
    </message>
    <message>
        <source>Fine grid</source>
        <translation>Feines Raster</translation>
    </message>
    <message>
        <source>Framing grid</source>
        <translation>Bildaufteilungsraster</translation>
    </message>
    <message>
        <source>Loupe magnification</source>
        <translation>Lupenvergrößerung</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CameraSettingsPanel</name>
    <message>
        <source>Reading the camera&apos;s settings...</source>
        <translation>Einstellungen der Kamera werden gelesen …</translation>
    </message>
    <message>
        <source>The settings cannot be read: %1</source>
        <translation>Die Einstellungen können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Setting %1 to %2...</source>
        <translation>%1 wird auf %2 gesetzt …</translation>
    </message>
    <message>
        <source>%1 is now %2.</source>
        <translation>%1 ist jetzt %2.</translation>
    </message>
    <message>
        <source>The camera did not take %1 = %2: %3</source>
        <translation>Die Kamera hat %1 = %2 nicht übernommen: %3</translation>
    </message>
    <message>
        <source>Aperture</source>
        <translation>Blende</translation>
    </message>
    <message>
        <source>Shutter speed</source>
        <translation>Verschlusszeit</translation>
    </message>
    <message>
        <source>ISO</source>
        <translation>ISO</translation>
    </message>
    <message>
        <source>White balance</source>
        <translation>Weißabgleich</translation>
    </message>
    <message>
        <source>Image format</source>
        <translation>Bildformat</translation>
    </message>
    <message>
        <source>Capture target</source>
        <translation>Speicherziel</translation>
    </message>
    <message>
        <source>Focus mode</source>
        <translation>Fokusmodus</translation>
    </message>
    <message>
        <source>unknown (not readable)</source>
        <translation>unbekannt (nicht lesbar)</translation>
    </message>
    <message>
        <source>not offered (the simulated rig renders one fixed exposure)</source>
        <translation>nicht angeboten (der simulierte Messaufbau erzeugt eine feste Belichtung)</translation>
    </message>
    <message>
        <source>not offered by this camera</source>
        <translation>von dieser Kamera nicht angeboten</translation>
    </message>
    <message>
        <source>Read-only on this camera</source>
        <translation>Bei dieser Kamera schreibgeschützt</translation>
    </message>
    <message>
        <source>Read settings from the camera</source>
        <translation>Einstellungen von der Kamera lesen</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CapturePanel</name>
    <message>
        <source>Specimen %1: capturing, then grading (see the Jobs dock). You can enter the next specimen now.</source>
        <translation>Probe %1: wird aufgenommen, danach bewertet (siehe Fenster „Aufträge“). Sie können jetzt die nächste Probe eingeben.</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>Probe</translation>
    </message>
    <message>
        <source>Specimen &amp;ID:</source>
        <translation>Proben-&amp;ID:</translation>
    </message>
    <message>
        <source>&amp;Lot:</source>
        <translation>&amp;Charge:</translation>
    </message>
    <message>
        <source>&amp;Fabric:</source>
        <translation>&amp;Stoff:</translation>
    </message>
    <message>
        <source>Fi&amp;bre content:</source>
        <translation>&amp;Faserzusammensetzung:</translation>
    </message>
    <message>
        <source>C&amp;onstruction:</source>
        <translation>&amp;Konstruktion:</translation>
    </message>
    <message>
        <source>Colo&amp;ur:</source>
        <translation>Fa&amp;rbe:</translation>
    </message>
    <message>
        <source>Test &amp;method:</source>
        <translation>Prüf&amp;methode:</translation>
    </message>
    <message>
        <source>&amp;Cycles (wash / abrasion):</source>
        <translation>&amp;Zyklen (Wäsche / Scheuern):</translation>
    </message>
    <message>
        <source>O&amp;perator:</source>
        <translation>&amp;Bediener:</translation>
    </message>
    <message>
        <source>scan or type, Enter starts</source>
        <translation>scannen oder eingeben, Eingabetaste startet</translation>
    </message>
    <message>
        <source>SIMULATED specimen (no camera attached)</source>
        <translation>SIMULIERTE Probe (keine Kamera angeschlossen)</translation>
    </message>
    <message>
        <source>The simulated rig renders this specimen; it is not a real measurement.</source>
        <translation>Diese Probe wird vom simulierten Messaufbau erzeugt; es handelt sich nicht um eine echte Messung.</translation>
    </message>
    <message>
        <source>Texture:</source>
        <translation>Textur:</translation>
    </message>
    <message>
        <source>Wrinkle severity (0-1):</source>
        <translation>Knitterstärke (0-1):</translation>
    </message>
    <message>
        <source>Pilling grade (5-1):</source>
        <translation>Pillingnote (5-1):</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>Captures at %1 x %2 (scale %3; setting capture/simulated_scale).</source>
        <translation>Aufnahme mit %1 x %2 (Maßstab %3; Einstellung capture/simulated_scale).</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>Aufnehmen &amp;&amp; Bewerten</translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation>Aufnahmen sind deaktiviert: %1</translation>
    </message>
    <message numerus="yes">
        <source>Start a test (its ID), then capture its %n specimen(s).</source>
        <translation>
            <numerusform>Eine Prüfung starten (mit ihrer ID), dann ihre %n Probe aufnehmen.</numerusform>
            <numerusform>Eine Prüfung starten (mit ihrer ID), dann ihre %n Proben aufnehmen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Test %1: specimen %2 of %3 next.</source>
        <translation>Prüfung %1: als Nächstes Probe %2 von %3.</translation>
    </message>
    <message>
        <source>Test %1 has all %2 specimens; start the next test.</source>
        <translation>Prüfung %1 hat alle %2 Proben; starten Sie die nächste Prüfung.</translation>
    </message>
    <message>
        <source>Test %1 started (%2).</source>
        <translation>Prüfung %1 gestartet (%2).</translation>
    </message>
    <message>
        <source>Specimen %1 has no stored capture to re-grade.</source>
        <translation>Für Probe %1 gibt es keine gespeicherte Aufnahme zum Neubewerten.</translation>
    </message>
    <message>
        <source>Specimen %1: re-grading its stored capture with the current model (the old result is kept).</source>
        <translation>Probe %1: Die gespeicherte Aufnahme wird mit dem aktuellen Modell neu bewertet (das alte Ergebnis bleibt erhalten).</translation>
    </message>
    <message>
        <source>Re-grade the stored capture of %1</source>
        <translation>Gespeicherte Aufnahme von %1 neu bewerten</translation>
    </message>
    <message>
        <source>Start a test first (Triplicate test: enter its ID, then Start test).</source>
        <translation>Zuerst eine Prüfung starten (Dreifachprüfung: ID eingeben, dann „Prüfung starten“).</translation>
    </message>
    <message>
        <source>Test %1 has all its specimens; start the next test.</source>
        <translation>Prüfung %1 hat alle ihre Proben; starten Sie die nächste Prüfung.</translation>
    </message>
    <message>
        <source>Specimen %1: %2 repetitions queued (study %3); the spread is shown when all are graded.</source>
        <translation>Probe %1: %2 Wiederholungen eingereiht (Studie %3); die Streuung wird angezeigt, sobald alle bewertet sind.</translation>
    </message>
    <message>
        <source>Specimen %1 (%2 of %3 of test %4): capturing, then grading.</source>
        <translation>Probe %1 (%2 von %3 der Prüfung %4): wird aufgenommen, danach bewertet.</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Capture:</source>
        <translation>Aufnahme:</translation>
    </message>
    <message>
        <source>&amp;Test ID:</source>
        <translation>&amp;Prüf-ID:</translation>
    </message>
    <message>
        <source>&amp;Repetitions:</source>
        <translation>&amp;Wiederholungen:</translation>
    </message>
    <message>
        <source>Single specimen</source>
        <translation>Einzelprobe</translation>
    </message>
    <message>
        <source>Triplicate test (3 specimens)</source>
        <translation>Dreifachprüfung (3 Proben)</translation>
    </message>
    <message>
        <source>Repeatability study (same specimen N times)</source>
        <translation>Wiederholbarkeitsstudie (dieselbe Probe N-mal)</translation>
    </message>
    <message>
        <source>Start test</source>
        <translation>Prüfung starten</translation>
    </message>
    <message>
        <source>e.g. T-2026-001</source>
        <translation>z. B. T-2026-001</translation>
    </message>
    <message>
        <source>The specimen is placed on the table again before every repetition.</source>
        <translation>Die Probe wird vor jeder Wiederholung erneut auf den Tisch gelegt.</translation>
    </message>
    <message>
        <source>Captures are refused: %1</source>
        <translation>Aufnahmen werden verweigert: %1</translation>
    </message>
    <message>
        <source>Calibration: %1 (%2)</source>
        <translation>Kalibrierung: %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>Calibration: %1, %n day(s) old</source>
        <translation>
            <numerusform>Kalibrierung: %1, %n Tag alt</numerusform>
            <numerusform>Kalibrierung: %1, %n Tage alt</numerusform>
        </translation>
    </message>
    <message>
        <source>Calibration: %1</source>
        <translation>Kalibrierung: %1</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>Looking for the tethered cameras...</source>
        <translation>Angeschlossene Kameras werden gesucht …</translation>
    </message>
    <message>
        <source>Setting up the rig...</source>
        <translation>Messaufbau wird eingerichtet …</translation>
    </message>
    <message>
        <source>Folder of image pairs to replay</source>
        <translation>Ordner mit abzuspielenden Bildpaaren</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::CaptureSession</name>
    <message>
        <source>Capture %1</source>
        <translation>Aufnahme %1</translation>
    </message>
    <message>
        <source>Grade %1</source>
        <translation>Bewertung %1</translation>
    </message>
    <message>
        <source>Enter or scan a specimen ID first.</source>
        <translation>Zuerst eine Proben-ID eingeben oder scannen.</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is being captured or graded right now; use a new ID.</source>
        <translation>Die Proben-ID „%1“ wird gerade aufgenommen oder bewertet; bitte eine neue ID verwenden.</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>Die Ergebnisdatenbank kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>Capture failed: %1</source>
        <translation>Aufnahme fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Grading failed: %1</source>
        <translation>Bewertung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Re-grade %1</source>
        <translation>%1 neu bewerten</translation>
    </message>
    <message>
        <source>Captures are disabled: %1</source>
        <translation>Aufnahmen sind deaktiviert: %1</translation>
    </message>
    <message>
        <source>Specimen ID &quot;%1&quot; is already used in %2; every specimen needs its own ID. Scan or type a new ID, or re-grade the stored capture of &quot;%1&quot; with the current model.</source>
        <translation>Die Proben-ID „%1“ wird bereits in %2 verwendet; jede Probe braucht eine eigene ID. Scannen oder geben Sie eine neue ID ein, oder bewerten Sie die gespeicherte Aufnahme von „%1“ mit dem aktuellen Modell neu.</translation>
    </message>
    <message>
        <source>Enter a test ID first.</source>
        <translation>Zuerst eine Prüf-ID eingeben.</translation>
    </message>
    <message>
        <source>Tests cannot be started: %1</source>
        <translation>Prüfungen können nicht gestartet werden: %1</translation>
    </message>
    <message>
        <source>Test ID &quot;%1&quot; is already used; give the new test its own ID.</source>
        <translation>Die Prüf-ID „%1“ wird bereits verwendet; geben Sie der neuen Prüfung eine eigene ID.</translation>
    </message>
    <message>
        <source>A repeatability study needs at least 2 repetitions.</source>
        <translation>Eine Wiederholbarkeitsstudie braucht mindestens 2 Wiederholungen.</translation>
    </message>
    <message>
        <source>Re-grading is disabled: %1</source>
        <translation>Neubewertung ist deaktiviert: %1</translation>
    </message>
    <message>
        <source>Specimen &quot;%1&quot; is being graded right now; wait until it is done.</source>
        <translation>Probe „%1“ wird gerade bewertet; warten Sie, bis dies abgeschlossen ist.</translation>
    </message>
    <message>
        <source>Prepare re-grade %1</source>
        <translation>Neubewertung %1 vorbereiten</translation>
    </message>
    <message>
        <source>Simulated rig (renders simulated specimens; not a real measurement)</source>
        <translation>Simulierter Messaufbau (rendert simulierte Proben; keine echte Messung)</translation>
    </message>
    <message>
        <source>Folder replay: %1 (left %2, right %3)</source>
        <translation>Ordner abspielen: %1 (links %2, rechts %3)</translation>
    </message>
    <message>
        <source>Tethered cameras: left %1, right %2</source>
        <translation>Angeschlossene Kameras: links %1, rechts %2</translation>
    </message>
    <message>
        <source>The rig is being set up; wait a moment.</source>
        <translation>Der Messaufbau wird eingerichtet; bitte einen Moment warten.</translation>
    </message>
    <message numerus="yes">
        <source>%n capture(s) are queued or running on this rig; change the rig when they are saved.</source>
        <translation>
            <numerusform>%n Aufnahme wartet oder läuft auf diesem Messaufbau; den Messaufbau erst wechseln, wenn sie gespeichert ist.</numerusform>
            <numerusform>%n Aufnahmen warten oder laufen auf diesem Messaufbau; den Messaufbau erst wechseln, wenn sie gespeichert sind.</numerusform>
        </translation>
    </message>
    <message>
        <source>Choose the folder to replay first.</source>
        <translation>Zuerst den abzuspielenden Ordner wählen.</translation>
    </message>
    <message>
        <source>Only one camera detected: %1. The stereo rig needs a second camera: connect and switch on the second one, then Rescan.</source>
        <translation>Nur eine Kamera erkannt: %1. Der Stereo-Messaufbau braucht eine zweite Kamera: die zweite anschließen und einschalten, dann „Erneut suchen“.</translation>
    </message>
    <message>
        <source>A camera was detected but cannot be used: %1. Then Rescan.</source>
        <translation>Eine Kamera wurde erkannt, kann aber nicht verwendet werden: %1. Danach „Erneut suchen“.</translation>
    </message>
    <message>
        <source>The folder %1 cannot be replayed: %2</source>
        <translation>Der Ordner %1 kann nicht abgespielt werden: %2</translation>
    </message>
    <message>
        <source>The tethered cameras cannot be used: %1</source>
        <translation>Die angeschlossenen Kameras können nicht verwendet werden: %1</translation>
    </message>
    <message>
        <source>Using the simulated rig until then.</source>
        <translation>Bis dahin wird der simulierte Messaufbau verwendet.</translation>
    </message>
    <message>
        <source>The simulated rig&apos;s sides are fixed; swapping is for tethered cameras and folders.</source>
        <translation>Die Seiten des simulierten Messaufbaus sind fest; Tauschen gibt es für angeschlossene Kameras und Ordner.</translation>
    </message>
    <message>
        <source>No tethered camera detected: %1</source>
        <translation>Keine angeschlossene Kamera erkannt: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ExportDialog</name>
    <message>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>any</source>
        <translation>alle</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>Date range:</source>
        <translation>Zeitraum:</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>Charge:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Methode:</translation>
    </message>
    <message>
        <source>Folder:</source>
        <translation>Ordner:</translation>
    </message>
    <message>
        <source>File name (.pdf and .csv):</source>
        <translation>Dateiname (.pdf und .csv):</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportieren</translation>
    </message>
    <message>
        <source>Export to folder</source>
        <translation>In Ordner exportieren</translation>
    </message>
    <message>
        <source>Choose a folder and a file name first.</source>
        <translation>Zuerst einen Ordner und einen Dateinamen wählen.</translation>
    </message>
    <message>
        <source>The date range ends before it starts.</source>
        <translation>Der Zeitraum endet, bevor er beginnt.</translation>
    </message>
    <message>
        <source>Export report (%1)</source>
        <translation>Bericht exportieren (%1)</translation>
    </message>
    <message>
        <source>Exporting %1 (see the Jobs dock)...</source>
        <translation>%1 wird exportiert (siehe Fenster „Aufträge“) …</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) exported to %1 and %2</source>
        <translation>
            <numerusform>%n Probe nach %1 und %2 exportiert</numerusform>
            <numerusform>%n Proben nach %1 und %2 exportiert</numerusform>
        </translation>
    </message>
    <message>
        <source>The export was cancelled.</source>
        <translation>Der Export wurde abgebrochen.</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::HistoryPanel</name>
    <message>
        <source>No results yet: %1 does not exist.</source>
        <translation>Noch keine Ergebnisse: %1 existiert nicht.</translation>
    </message>
    <message>
        <source> (overridden)</source>
        <translation> (überschrieben)</translation>
    </message>
    <message numerus="yes">
        <source>%n result(s) in %1</source>
        <translation>
            <numerusform>%n Ergebnis in %1</numerusform>
            <numerusform>%n Ergebnisse in %1</numerusform>
        </translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Lot:</source>
        <translation>Charge:</translation>
    </message>
    <message>
        <source>Specimen:</source>
        <translation>Probe:</translation>
    </message>
    <message>
        <source>Method:</source>
        <translation>Methode:</translation>
    </message>
    <message>
        <source>any</source>
        <translation>alle</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>Suchen</translation>
    </message>
    <message>
        <source>Captured (UTC)</source>
        <translation>Aufgenommen (UTC)</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>Probe</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>Charge</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Smoothness</source>
        <translation>Glätte</translation>
    </message>
    <message>
        <source>Pilling</source>
        <translation>Pilling</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Re-grade with current model</source>
        <translation>Mit aktuellem Modell neu bewerten</translation>
    </message>
    <message>
        <source>Grades the selected capture again; its earlier result is kept.</source>
        <translation>Bewertet die ausgewählte Aufnahme erneut; ihr früheres Ergebnis bleibt erhalten.</translation>
    </message>
    <message>
        <source>Repeatability study...</source>
        <translation>Wiederholbarkeitsstudie …</translation>
    </message>
    <message>
        <source>Export report...</source>
        <translation>Bericht exportieren …</translation>
    </message>
    <message>
        <source>One PDF summary report and a CSV of the date range, lot and method chosen</source>
        <translation>Ein PDF-Übersichtsbericht und eine CSV-Datei für den gewählten Zeitraum, die Charge und die Methode</translation>
    </message>
    <message>
        <source>Test / study</source>
        <translation>Prüfung / Studie</translation>
    </message>
    <message>
        <source>Grade:</source>
        <translation>Note:</translation>
    </message>
    <message>
        <source>Smoothness (AATCC TM124)</source>
        <translation>Glätte (AATCC TM124)</translation>
    </message>
    <message>
        <source>Fuzzing (Cotton Inc.)</source>
        <translation>Fusseln (Cotton Inc.)</translation>
    </message>
    <message>
        <source>Only results with a grade of this scale in the range on the right</source>
        <translation>Nur Ergebnisse mit einer Note dieser Skala im Bereich rechts</translation>
    </message>
    <message>
        <source>Fuzzing</source>
        <translation>Fusseln</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobTableModel</name>
    <message>
        <source>Queued</source>
        <translation>Wartend</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Cancelled</source>
        <translation>Abgebrochen</translation>
    </message>
    <message>
        <source>Failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1/%2 %3</source>
        <translation>%1/%2 %3</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>Auftrag</translation>
    </message>
    <message>
        <source>Stage</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>Fortschritt</translation>
    </message>
    <message>
        <source>Elapsed</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::JobsDock</name>
    <message>
        <source>Jobs</source>
        <translation>Aufträge</translation>
    </message>
    <message>
        <source>Clear finished</source>
        <translation>Abgeschlossene entfernen</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LivePreview</name>
    <message>
        <source>Stop live view</source>
        <translation>Live-Ansicht beenden</translation>
    </message>
    <message>
        <source>Start live view</source>
        <translation>Live-Ansicht starten</translation>
    </message>
    <message>
        <source>Copying the left camera&apos;s settings to the right camera...</source>
        <translation>Einstellungen der linken Kamera werden auf die rechte Kamera übertragen …</translation>
    </message>
    <message>
        <source>The settings were not copied: %1</source>
        <translation>Die Einstellungen wurden nicht übertragen: %1</translation>
    </message>
    <message>
        <source>Neither camera offers settings that can be copied.</source>
        <translation>Keine der beiden Kameras bietet übertragbare Einstellungen.</translation>
    </message>
    <message numerus="yes">
        <source>%n setting(s) copied to the right camera</source>
        <translation>
            <numerusform>%n Einstellung auf die rechte Kamera übertragen</numerusform>
            <numerusform>%n Einstellungen auf die rechte Kamera übertragen</numerusform>
        </translation>
    </message>
    <message>
        <source>; not copied:</source>
        <translation>; nicht übertragen:</translation>
    </message>
    <message>
        <source>; both cameras now have the same settings.</source>
        <translation>; beide Kameras haben jetzt dieselben Einstellungen.</translation>
    </message>
    <message>
        <source>Same settings on both</source>
        <translation>Gleiche Einstellungen für beide</translation>
    </message>
    <message>
        <source>Copies the left camera&apos;s settings to the right camera where both offer them</source>
        <translation>Überträgt die Einstellungen der linken Kamera auf die rechte, soweit beide sie anbieten</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::LogDock</name>
    <message numerus="yes">
        <source>%n log line(s) not shown here (too many at once); the log file has them</source>
        <translation>
            <numerusform>%n Protokollzeile hier nicht angezeigt (zu viele auf einmal); sie steht in der Protokolldatei</numerusform>
            <numerusform>%n Protokollzeilen hier nicht angezeigt (zu viele auf einmal); sie stehen in der Protokolldatei</numerusform>
        </translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>&amp;Show:</source>
        <translation>&amp;Anzeigen:</translation>
    </message>
    <message>
        <source>Debug and above</source>
        <translation>Debug und höher</translation>
    </message>
    <message>
        <source>Info and above</source>
        <translation>Info und höher</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Warnungen und Fehler</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Nur Fehler</translation>
    </message>
    <message>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::MainWindow</name>
    <message>
        <source>%1 finished in %2</source>
        <translation>%1 abgeschlossen in %2</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>FabricQA</source>
        <translation>FabricQA</translation>
    </message>
    <message>
        <source>FabricQA - %1</source>
        <translation>FabricQA – %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open Data Folder</source>
        <translation>Datenordner ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Show the folder where sessions and results are kept</source>
        <translation>Den Ordner anzeigen, in dem Sitzungen und Ergebnisse liegen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>Toolbar</source>
        <translation>Werkzeugleiste</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>E&amp;xtras</translation>
    </message>
    <message>
        <source>&amp;Self-test</source>
        <translation>&amp;Selbsttest</translation>
    </message>
    <message>
        <source>Check the resources folder, the data folder and the image codecs in a short job</source>
        <translation>Ressourcenordner, Datenordner und Bildcodecs in einem kurzen Auftrag prüfen</translation>
    </message>
    <message>
        <source>S&amp;ettings...</source>
        <translation>&amp;Einstellungen …</translation>
    </message>
    <message>
        <source>Language, lab name, data folder, log level and job queue</source>
        <translation>Sprache, Laborname, Datenordner, Protokollstufe und Auftragswarteschlange</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About FabricQA</source>
        <translation>Ü&amp;ber FabricQA</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>&amp;Installation and Paths</source>
        <translation>&amp;Installation und Pfade</translation>
    </message>
    <message>
        <source>Capture &amp;&amp; Grade</source>
        <translation>Aufnehmen &amp;&amp; Bewerten</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Installation</source>
        <translation>Installation</translation>
    </message>
    <message>
        <source>&amp;Calibrate the Rig...</source>
        <translation>Messaufbau &amp;kalibrieren …</translation>
    </message>
    <message>
        <source>Calibrate both cameras and the pair with a printed target, step by step</source>
        <translation>Beide Kameras und das Kamerapaar Schritt für Schritt mit einer gedruckten Kalibriertafel kalibrieren</translation>
    </message>
    <message>
        <source>&amp;Grade Models...</source>
        <translation>&amp;Notenmodelle …</translation>
    </message>
    <message>
        <source>Installed grade models, their fit, and refitting them from rated specimens</source>
        <translation>Installierte Notenmodelle, ihre Anpassungsgüte und ihre Neuanpassung anhand bewerteter Proben</translation>
    </message>
    <message>
        <source>&amp;Export Reports...</source>
        <translation>Berichte &amp;exportieren …</translation>
    </message>
    <message>
        <source>One PDF summary report and a CSV of a date range, lot and method (the History tab&apos;s filters)</source>
        <translation>Ein PDF-Übersichtsbericht und eine CSV-Datei für Zeitraum, Charge und Methode (die Filter des Verlaufs)</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ModelsWindow</name>
    <message>
        <source>Refit to see the new model&apos;s cross-validated error here before it is activated.</source>
        <translation>Neu anpassen, um hier den kreuzvalidierten Fehler des neuen Modells zu sehen, bevor es aktiviert wird.</translation>
    </message>
    <message>
        <source>No usable active model for this scale: %1</source>
        <translation>Kein verwendbares aktives Modell für diese Skala: %1</translation>
    </message>
    <message>
        <source>unreadable: %1</source>
        <translation>nicht lesbar: %1</translation>
    </message>
    <message>
        <source>(legacy)</source>
        <translation>(Altformat)</translation>
    </message>
    <message>
        <source>active</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>shipped</source>
        <translation>mitgeliefert</translation>
    </message>
    <message>
        <source>lab</source>
        <translation>Labor</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>Datei: %1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>Name: %1</translation>
    </message>
    <message>
        <source>Created: %1</source>
        <translation>Erstellt: %1</translation>
    </message>
    <message>
        <source>Training set: %1</source>
        <translation>Trainingsdatensatz: %1</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Hinweise: %1</translation>
    </message>
    <message>
        <source>Reproduce: %1</source>
        <translation>Reproduzieren: %1</translation>
    </message>
    <message>
        <source>This file is not a usable model: %1</source>
        <translation>Diese Datei ist kein verwendbares Modell: %1</translation>
    </message>
    <message>
        <source>Specimen</source>
        <translation>Probe</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>Observer %1</source>
        <translation>Beobachter %1</translation>
    </message>
    <message>
        <source>Mean rating</source>
        <translation>Mittlere Bewertung</translation>
    </message>
    <message>
        <source>Grade</source>
        <translation>Note</translation>
    </message>
    <message>
        <source>(no rating)</source>
        <translation>(keine Bewertung)</translation>
    </message>
    <message>
        <source>(missing)</source>
        <translation>(fehlt)</translation>
    </message>
    <message>
        <source>There is no results database yet: grade specimens first, or import a feature CSV.</source>
        <translation>Es gibt noch keine Ergebnisdatenbank: Bewerten Sie zuerst Proben oder importieren Sie eine Merkmals-CSV.</translation>
    </message>
    <message>
        <source>The results database cannot be read: %1</source>
        <translation>Die Ergebnisdatenbank kann nicht gelesen werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added; %1 already in the set.</source>
        <translation>
            <numerusform>%n Probe hinzugefügt; %1 bereits im Datensatz.</numerusform>
            <numerusform>%n Proben hinzugefügt; %1 bereits im Datensatz.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) added: enter the three observers&apos; ratings.</source>
        <translation>
            <numerusform>%n Probe hinzugefügt: Geben Sie die Bewertungen der drei Beobachter ein.</numerusform>
            <numerusform>%n Proben hinzugefügt: Geben Sie die Bewertungen der drei Beobachter ein.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n row(s) imported from %1.</source>
        <translation>
            <numerusform>%n Zeile aus %1 importiert.</numerusform>
            <numerusform>%n Zeilen aus %1 importiert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot import %1: %2</source>
        <translation>%1 kann nicht importiert werden: %2</translation>
    </message>
    <message numerus="yes">
        <source>%n specimen(s) of the active model added.</source>
        <translation>
            <numerusform>%n Probe des aktiven Modells hinzugefügt.</numerusform>
            <numerusform>%n Proben des aktiven Modells hinzugefügt.</numerusform>
        </translation>
    </message>
    <message>
        <source>The active model&apos;s feature table &apos;%1&apos; is not available; import a CSV instead.</source>
        <translation>Die Merkmalstabelle „%1“ des aktiven Modells ist nicht verfügbar; importieren Sie stattdessen eine CSV-Datei.</translation>
    </message>
    <message>
        <source>Add measured specimens</source>
        <translation>Gemessene Proben hinzufügen</translation>
    </message>
    <message>
        <source>Lot</source>
        <translation>Charge</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Methode</translation>
    </message>
    <message>
        <source>Select the specimens that observers rated:</source>
        <translation>Die von Beobachtern bewerteten Proben auswählen:</translation>
    </message>
    <message>
        <source>Import rated specimens</source>
        <translation>Bewertete Proben importieren</translation>
    </message>
    <message>
        <source>Feature tables (*.csv);;All files (*)</source>
        <translation>Merkmalstabellen (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>A refit is already running.</source>
        <translation>Eine Neuanpassung läuft bereits.</translation>
    </message>
    <message>
        <source>Refitting in the job queue...</source>
        <translation>Neuanpassung in der Auftragswarteschlange …</translation>
    </message>
    <message>
        <source>An activation is already running.</source>
        <translation>Eine Aktivierung läuft bereits.</translation>
    </message>
    <message>
        <source>Refit first: a model is activated only after its cross-validated error was shown.</source>
        <translation>Zuerst neu anpassen: Ein Modell wird erst aktiviert, nachdem sein kreuzvalidierter Fehler angezeigt wurde.</translation>
    </message>
    <message numerus="yes">
        <source>Refitted from %n specimen(s). Check the error above; the active model stays until you activate the new one.</source>
        <translation>
            <numerusform>Aus %n Probe neu angepasst. Prüfen Sie den Fehler oben; das aktive Modell bleibt, bis Sie das neue aktivieren.</numerusform>
            <numerusform>Aus %n Proben neu angepasst. Prüfen Sie den Fehler oben; das aktive Modell bleibt, bis Sie das neue aktivieren.</numerusform>
        </translation>
    </message>
    <message>
        <source>Refit cancelled; the active model stays active.</source>
        <translation>Neuanpassung abgebrochen; das aktive Modell bleibt aktiv.</translation>
    </message>
    <message>
        <source>Cannot refit: %1 The active model stays active.</source>
        <translation>Neuanpassung nicht möglich: %1 Das aktive Modell bleibt aktiv.</translation>
    </message>
    <message>
        <source>Version %1 is active for new grades (%2); the previous model stays installed and can be activated again.</source>
        <translation>Version %1 ist für neue Bewertungen aktiv (%2); das vorherige Modell bleibt installiert und kann wieder aktiviert werden.</translation>
    </message>
    <message>
        <source>Not activated: %1 The active model stays active.</source>
        <translation>Nicht aktiviert: %1 Das aktive Modell bleibt aktiv.</translation>
    </message>
    <message>
        <source>Grade Models</source>
        <translation>Notenmodelle</translation>
    </message>
    <message>
        <source>Grade scale:</source>
        <translation>Notenskala:</translation>
    </message>
    <message>
        <source>Installed models</source>
        <translation>Installierte Modelle</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Origin</source>
        <translation>Herkunft</translation>
    </message>
    <message>
        <source>Created</source>
        <translation>Erstellt</translation>
    </message>
    <message>
        <source>Training rows</source>
        <translation>Trainingszeilen</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Anpassung</translation>
    </message>
    <message>
        <source>Activate selected version</source>
        <translation>Ausgewählte Version aktivieren</translation>
    </message>
    <message>
        <source>Training set</source>
        <translation>Trainingsdatensatz</translation>
    </message>
    <message>
        <source>Add from history...</source>
        <translation>Aus Verlauf hinzufügen …</translation>
    </message>
    <message>
        <source>Import CSV...</source>
        <translation>CSV importieren …</translation>
    </message>
    <message>
        <source>Add active model&apos;s set</source>
        <translation>Datensatz des aktiven Modells hinzufügen</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>Ausgewählte entfernen</translation>
    </message>
    <message>
        <source>Folds:</source>
        <translation>Folds:</translation>
    </message>
    <message>
        <source>Repeats:</source>
        <translation>Wiederholungen:</translation>
    </message>
    <message>
        <source>Whole grades only</source>
        <translation>Nur ganze Noten</translation>
    </message>
    <message>
        <source>Refit</source>
        <translation>Neu anpassen</translation>
    </message>
    <message>
        <source>New model (not active)</source>
        <translation>Neues Modell (nicht aktiv)</translation>
    </message>
    <message>
        <source>Activate new model</source>
        <translation>Neues Modell aktivieren</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OptionForm</name>
    <message>
        <source>default: %1</source>
        <translation>Standard: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::OverrideDialog</name>
    <message>
        <source>Override the %1 grade</source>
        <translation>%1-Note überschreiben</translation>
    </message>
    <message>
        <source>Why the measured grade is wrong (kept in the audit log and shown in reports)</source>
        <translation>Warum die gemessene Note falsch ist (wird im Audit-Protokoll gespeichert und in Berichten angezeigt)</translation>
    </message>
    <message>
        <source>Measured grade:</source>
        <translation>Gemessene Note:</translation>
    </message>
    <message>
        <source>New grade:</source>
        <translation>Neue Note:</translation>
    </message>
    <message>
        <source>Who:</source>
        <translation>Wer:</translation>
    </message>
    <message>
        <source>Reason (required):</source>
        <translation>Begründung (erforderlich):</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>Zum Überschreiben ist eine Begründung erforderlich.</translation>
    </message>
    <message>
        <source>An override needs the name of who makes it.</source>
        <translation>Zum Überschreiben ist der Name der ausführenden Person erforderlich.</translation>
    </message>
    <message>
        <source>%1 is no grade of %2 (%3).</source>
        <translation>%1 ist keine Note von %2 (%3).</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ProfileChart</name>
    <message>
        <source>Cross-section: switch the tool on and drag a line on the surface</source>
        <translation>Querschnitt: Werkzeug einschalten und eine Linie auf der Oberfläche ziehen</translation>
    </message>
    <message>
        <source>distance along the line (mm)</source>
        <translation>Abstand entlang der Linie (mm)</translation>
    </message>
    <message>
        <source>height (mm)</source>
        <translation>Höhe (mm)</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (max - min): %1 mm over %2 mm</source>
        <translation>Knitteramplitude (max. – min.): %1 mm auf %2 mm</translation>
    </message>
    <message>
        <source>No known heights along this line</source>
        <translation>Keine bekannten Höhen entlang dieser Linie</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::RepeatabilityDialog</name>
    <message>
        <source>Repeatability study %1</source>
        <translation>Wiederholbarkeitsstudie %1</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>n</source>
        <translation>n</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>SD</source>
        <translation>SD</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Spannweite</translation>
    </message>
    <message>
        <source>CV %</source>
        <translation>VK %</translation>
    </message>
    <message>
        <source>R/d2</source>
        <translation>R/d2</translation>
    </message>
    <message>
        <source>r = 2.8 SD</source>
        <translation>r = 2,8 SD</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>PDF exportieren …</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren …</translation>
    </message>
    <message numerus="yes">
        <source>Specimen %1, %n repetition(s), re-placed before each. SD: sample standard deviation (the repeatability SD); R/d2: its estimate from the range; r: repeatability limit.</source>
        <translation>
            <numerusform>Probe %1, %n Wiederholung, vor jeder neu aufgelegt. SD: Stichproben-Standardabweichung (die Wiederhol-SD); R/d2: ihre Schätzung aus der Spannweite; r: Wiederholgrenze.</numerusform>
            <numerusform>Probe %1, %n Wiederholungen, vor jeder neu aufgelegt. SD: Stichproben-Standardabweichung (die Wiederhol-SD); R/d2: ihre Schätzung aus der Spannweite; r: Wiederholgrenze.</numerusform>
        </translation>
    </message>
    <message>
        <source>Export PDF</source>
        <translation>PDF exportieren</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation>Geschrieben nach %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::ResultPanel</name>
    <message>
        <source>No stored result for specimen %1 in %2.</source>
        <translation>Kein gespeichertes Ergebnis für Probe %1 in %2.</translation>
    </message>
    <message>
        <source>Specimen %1</source>
        <translation>Probe %1</translation>
    </message>
    <message>
        <source>No result yet</source>
        <translation>Noch kein Ergebnis</translation>
    </message>
    <message>
        <source>Capture &amp; Grade a specimen or open one from the history.</source>
        <translation>Eine Probe mit „Aufnehmen &amp; Bewerten“ prüfen oder eine aus dem Verlauf öffnen.</translation>
    </message>
    <message>
        <source>lot %1</source>
        <translation>Charge %1</translation>
    </message>
    <message>
        <source>%1 cycles</source>
        <translation>%1 Zyklen</translation>
    </message>
    <message>
        <source>captured %1</source>
        <translation>aufgenommen %1</translation>
    </message>
    <message>
        <source>operator %1</source>
        <translation>Bediener %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;incomplete pair&lt;/b&gt;</source>
        <translation>&lt;b&gt;unvollständiges Bildpaar&lt;/b&gt;</translation>
    </message>
    <message>
        <source>%1 smoothness</source>
        <translation>Glätte nach %1</translation>
    </message>
    <message>
        <source>%1 pilling</source>
        <translation>Pilling nach %1</translation>
    </message>
    <message>
        <source>continuous score %1</source>
        <translation>kontinuierlicher Wert %1</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>Konfidenz %1</translation>
    </message>
    <message>
        <source>overridden by %1 (measured %2): %3</source>
        <translation>überschrieben von %1 (gemessen %2): %3</translation>
    </message>
    <message>
        <source>model %1</source>
        <translation>Modell %1</translation>
    </message>
    <message>
        <source>Override...</source>
        <translation>Überschreiben …</translation>
    </message>
    <message>
        <source>Photo</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>Wrinkle map</source>
        <translation>Knitterkarte</translation>
    </message>
    <message>
        <source>Pill map</source>
        <translation>Pillkarte</translation>
    </message>
    <message>
        <source>Range map</source>
        <translation>Tiefenkarte</translation>
    </message>
    <message>
        <source>Wrinkle amplitude (mm)</source>
        <translation>Knitteramplitude (mm)</translation>
    </message>
    <message>
        <source>Wrinkle sharpness</source>
        <translation>Knitterschärfe</translation>
    </message>
    <message>
        <source>Pill height (mm)</source>
        <translation>Pillhöhe (mm)</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramme</translation>
    </message>
    <message>
        <source>No result is shown.</source>
        <translation>Es wird kein Ergebnis angezeigt.</translation>
    </message>
    <message>
        <source>An override needs a reason.</source>
        <translation>Zum Überschreiben ist eine Begründung erforderlich.</translation>
    </message>
    <message>
        <source>This result has no %1 grade.</source>
        <translation>Dieses Ergebnis hat keine %1-Note.</translation>
    </message>
    <message>
        <source>Override not saved</source>
        <translation>Überschreibung nicht gespeichert</translation>
    </message>
    <message>
        <source>Export PDF report</source>
        <translation>PDF-Bericht exportieren</translation>
    </message>
    <message>
        <source>Export CSV</source>
        <translation>CSV exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Specimen %1 in 3D</source>
        <translation>Probe %1 in 3D</translation>
    </message>
    <message>
        <source>Cannot open in 3D</source>
        <translation>3D-Ansicht kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Export PDF...</source>
        <translation>PDF exportieren …</translation>
    </message>
    <message>
        <source>Export CSV...</source>
        <translation>CSV exportieren …</translation>
    </message>
    <message>
        <source>Open in 3D...</source>
        <translation>In 3D öffnen …</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>Merkmal</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Re-graded with the current model; the earlier result is kept in the history.</source>
        <translation>Mit dem aktuellen Modell neu bewertet; das frühere Ergebnis bleibt im Verlauf erhalten.</translation>
    </message>
    <message>
        <source>%1: &lt;b&gt;%2&lt;/b&gt; (%3)</source>
        <translation>%1: &lt;b&gt;%2&lt;/b&gt; (%3)</translation>
    </message>
    <message>
        <source>Test %1 (%2 of %3 specimens graded): %4</source>
        <translation>Prüfung %1 (%2 von %3 Proben bewertet): %4</translation>
    </message>
    <message>
        <source>%1 is no grade of %2 (%3).</source>
        <translation>%1 ist keine Note von %2 (%3).</translation>
    </message>
    <message>
        <source>&lt;b&gt;Warning:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;Warnung:&lt;/b&gt; %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::RigBox</name>
    <message>
        <source>Rig</source>
        <translation>Messaufbau</translation>
    </message>
    <message>
        <source>Simulated rig</source>
        <translation>Simulierter Messaufbau</translation>
    </message>
    <message>
        <source>Tethered cameras (libgphoto2)</source>
        <translation>Angeschlossene Kameras (libgphoto2)</translation>
    </message>
    <message>
        <source>Folder replay</source>
        <translation>Ordner abspielen</translation>
    </message>
    <message>
        <source>The device Capture &amp; Grade uses (setting capture/device; the CLI&apos;s --device)</source>
        <translation>Das Gerät, das „Aufnehmen &amp; Bewerten“ verwendet (Einstellung capture/device; --device der Kommandozeile)</translation>
    </message>
    <message>
        <source>Rescan</source>
        <translation>Erneut suchen</translation>
    </message>
    <message>
        <source>Detect the tethered cameras again (after plugging one in or freeing it)</source>
        <translation>Angeschlossene Kameras erneut erkennen (nach dem Einstecken oder Freigeben einer Kamera)</translation>
    </message>
    <message>
        <source>Folder...</source>
        <translation>Ordner …</translation>
    </message>
    <message>
        <source>Choose another folder of image pairs to replay</source>
        <translation>Einen anderen Ordner mit abzuspielenden Bildpaaren wählen</translation>
    </message>
    <message>
        <source>Swap left/right</source>
        <translation>Links/rechts tauschen</translation>
    </message>
    <message>
        <source>Exchanges the two cameras&apos; sides and remembers it for these serials</source>
        <translation>Vertauscht die Seiten der beiden Kameras und merkt sich das für diese Seriennummern</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::SettingsDialog</name>
    <message>
        <source>Data folder</source>
        <translation>Datenordner</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>General</source>
        <translation>Allgemein</translation>
    </message>
    <message>
        <source>Jobs</source>
        <translation>Aufträge</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>La&amp;b name:</source>
        <translation>La&amp;borname:</translation>
    </message>
    <message>
        <source>&amp;Data folder:</source>
        <translation>&amp;Datenordner:</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>Log le&amp;vel:</source>
        <translation>Pro&amp;tokollstufe:</translation>
    </message>
    <message>
        <source>Debug</source>
        <translation>Debug</translation>
    </message>
    <message>
        <source>Info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>Warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Changes to the job queue take effect the next time FabricQA starts.</source>
        <translation>Änderungen an der Auftragswarteschlange werden beim nächsten Start von FabricQA wirksam.</translation>
    </message>
    <message>
        <source>Restore &amp;Defaults</source>
        <translation>Standard&amp;werte wiederherstellen</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>shown in the title bar</source>
        <translation>wird in der Titelleiste angezeigt</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::SurfaceViewer</name>
    <message>
        <source>3D view</source>
        <translation>3D-Ansicht</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Oben</translation>
    </message>
    <message>
        <source>Oblique</source>
        <translation>Schräg</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Link views</source>
        <translation>Ansichten koppeln</translation>
    </message>
    <message>
        <source>The views of every 3D window with this on turn together (compare specimens)</source>
        <translation>Die Ansichten aller 3D-Fenster, bei denen dies eingeschaltet ist, drehen sich gemeinsam (Proben vergleichen)</translation>
    </message>
    <message>
        <source>Orthographic</source>
        <translation>Orthografisch</translation>
    </message>
    <message>
        <source>Height x</source>
        <translation>Höhe x</translation>
    </message>
    <message>
        <source>Vertical exaggeration (1x to 100x)</source>
        <translation>Überhöhung (1x bis 100x)</translation>
    </message>
    <message>
        <source>Colour by height</source>
        <translation>Nach Höhe einfärben</translation>
    </message>
    <message>
        <source>Photo texture</source>
        <translation>Fototextur</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Colour range</source>
        <translation>Farbbereich</translation>
    </message>
    <message>
        <source>Auto range</source>
        <translation>Automatischer Bereich</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Anzeigen</translation>
    </message>
    <message>
        <source>Wrinkle ridges</source>
        <translation>Knitterkämme</translation>
    </message>
    <message>
        <source>Wrinkle valleys</source>
        <translation>Knittertäler</translation>
    </message>
    <message>
        <source>Pills</source>
        <translation>Pills</translation>
    </message>
    <message>
        <source>Reference plane</source>
        <translation>Referenzebene</translation>
    </message>
    <message>
        <source>Leveling surface</source>
        <translation>Ausgleichsfläche</translation>
    </message>
    <message>
        <source>Specimen boundary</source>
        <translation>Probenrand</translation>
    </message>
    <message>
        <source>Colour bar</source>
        <translation>Farbskala</translation>
    </message>
    <message>
        <source>Axes (mm)</source>
        <translation>Achsen (mm)</translation>
    </message>
    <message>
        <source>Cross-section</source>
        <translation>Querschnitt</translation>
    </message>
    <message>
        <source>Drag a line on the surface to plot its height profile</source>
        <translation>Eine Linie auf der Oberfläche ziehen, um ihr Höhenprofil darzustellen</translation>
    </message>
    <message>
        <source>Screenshot...</source>
        <translation>Bildschirmfoto …</translation>
    </message>
    <message>
        <source>Export surface...</source>
        <translation>Oberfläche exportieren …</translation>
    </message>
    <message>
        <source>Loading %p%</source>
        <translation>Lade %p%</translation>
    </message>
    <message>
        <source>Loading %1 ...</source>
        <translation>Lade %1 …</translation>
    </message>
    <message>
        <source>(not in the folder: %1)</source>
        <translation>(nicht im Ordner: %1)</translation>
    </message>
    <message>
        <source>%1 x %2 samples at %3 mm; shown every %4 (still), %5 (moving)</source>
        <translation>%1 x %2 Messpunkte im Abstand %3 mm; angezeigt mit Schrittweite %4 (ruhend), %5 (bewegt)</translation>
    </message>
    <message>
        <source>Point the surface to read x, y and height</source>
        <translation>Auf die Oberfläche zeigen, um x, y und Höhe abzulesen</translation>
    </message>
    <message>
        <source>x %1 mm   y %2 mm   height %3 mm</source>
        <translation>x %1 mm   y %2 mm   Höhe %3 mm</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Screenshot size</source>
        <translation>Größe des Bildschirmfotos</translation>
    </message>
    <message>
        <source>Width x height in pixels:</source>
        <translation>Breite x Höhe in Pixeln:</translation>
    </message>
    <message>
        <source>Screenshot</source>
        <translation>Bildschirmfoto</translation>
    </message>
    <message>
        <source>Export surface</source>
        <translation>Oberfläche exportieren</translation>
    </message>
    <message>
        <source>PLY mesh (*.ply);;STL mesh (*.stl);;Wavefront OBJ (*.obj)</source>
        <translation>PLY-Netz (*.ply);;STL-Netz (*.stl);;Wavefront OBJ (*.obj)</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::WelcomePanel</name>
    <message>
        <source>%1 running, %2 queued, %3 done, %4 failed, %5 cancelled</source>
        <translation>%1 laufend, %2 wartend, %3 fertig, %4 fehlgeschlagen, %5 abgebrochen</translation>
    </message>
    <message>
        <source>FabricQA %1</source>
        <translation>FabricQA %1</translation>
    </message>
    <message>
        <source>3D fabric wrinkle and pilling grading workstation.</source>
        <translation>Arbeitsplatz zur 3D-Bewertung von Knitterung und Pilling an Textilien.</translation>
    </message>
    <message>
        <source>Lab:</source>
        <translation>Labor:</translation>
    </message>
    <message>
        <source>(not set; see Tools &gt; Settings)</source>
        <translation>(nicht festgelegt; siehe Extras &gt; Einstellungen)</translation>
    </message>
    <message>
        <source>Data folder:</source>
        <translation>Datenordner:</translation>
    </message>
    <message>
        <source>Log file:</source>
        <translation>Protokolldatei:</translation>
    </message>
    <message>
        <source>Settings file:</source>
        <translation>Einstellungsdatei:</translation>
    </message>
    <message>
        <source>Resources:</source>
        <translation>Ressourcen:</translation>
    </message>
    <message>
        <source>Jobs:</source>
        <translation>Aufträge:</translation>
    </message>
    <message>
        <source>Run &amp;Self-test</source>
        <translation>&amp;Selbsttest ausführen</translation>
    </message>
    <message>
        <source>Open &amp;Data Folder</source>
        <translation>&amp;Datenordner öffnen</translation>
    </message>
    <message>
        <source>Libraries: %1</source>
        <translation>Bibliotheken: %1</translation>
    </message>
</context>
<context>
    <name>fabricqa::ui::WorkflowLinks</name>
    <message>
        <source>Re-grading %1 with the current model (the earlier result is kept); see the Jobs dock.</source>
        <translation>%1 wird mit dem aktuellen Modell neu bewertet (das frühere Ergebnis bleibt erhalten); siehe Fenster „Aufträge“.</translation>
    </message>
</context>
</TS>
