package io.github.cnl.cli;

import io.github.cnl.experiment.FileErrors;
import io.github.cnl.tasks.table.CsvText;
import java.io.IOException;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/**
 * The option of the table commands ({@code learn}, {@code predict}, {@code score}) that says how
 * their CSV files are written: {@code --delimiter , | ; | tab | |}, the comma by default. The
 * predictions are written with the delimiter of the query.
 */
final class CsvOptions {

    @Option(names = "--delimiter", paramLabel = ",|;|tab|'|'",
            description = "The character between cells of the CSV files: ',' (default), ';', 'tab' or '|'.")
    String delimiter = ",";

    /** For picocli. */
    CsvOptions() {
    }

    /**
     * @param spec the command, for the usage error
     * @return the delimiter's character
     * @throws picocli.CommandLine.ParameterException if it is not one of the accepted ones
     */
    char delimiter(CommandSpec spec) {
        return switch (delimiter) {
            case "," -> ',';
            case ";" -> ';';
            case "|" -> '|';
            case "tab", "\\t", "\t" -> '\t';
            default -> throw Cli.usage(spec, "--delimiter must be ',', ';', 'tab' or '|', got '" + delimiter + "'");
        };
    }

    /**
     * Reads a CSV file named by an option, refusing it on one line.
     *
     * @param spec the command
     * @param option the option's name, for the message
     * @param file the file
     * @return its cells
     * @throws Refused if the file cannot be read or is malformed
     */
    CsvText read(CommandSpec spec, String option, Path file) {
        char d = delimiter(spec);
        try {
            return CsvText.read(file, d);
        } catch (IllegalArgumentException e) {
            throw new Refused(e.getMessage());
        } catch (IOException e) {
            throw new Refused(FileErrors.unreadable(option, file, e));
        }
    }

    /** An input refused: the command prints the message on one line and exits with 2. */
    static final class Refused extends RuntimeException {

        private static final long serialVersionUID = 1L;

        /** @param message one line */
        Refused(String message) {
            super(message, null, false, false);
        }
    }
}
