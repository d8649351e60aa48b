<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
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
        <source>Specimen ID &quot;%1&quot; is already used in %2; every specimen needs its own ID.</source>
        <translation>Die Proben-ID „%1“ wird bereits in %2 verwendet; jede Probe braucht eine eigene ID.</translation>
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
</TS>
