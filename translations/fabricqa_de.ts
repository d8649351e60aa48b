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
            <source>A workstation for textile QA labs: it reconstructs a fabric specimen's surface in 3D from a calibrated stereo pair of cameras and grades wrinkling and pilling from it.</source>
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
    </context>
    <context>
        <name>fabricqa::ui::OptionForm</name>
        <message>
            <source>default: %1</source>
            <translation>Standard: %1</translation>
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
