package io.github.cnl.cli;

import io.github.cnl.experiment.FileErrors;
import java.io.IOException;
import java.nio.file.Path;
import picocli.CommandLine.Model.CommandSpec;

/** The files a user names on the command line: refusing them on one line, before any work. */
final class UserFiles {

    private UserFiles() {
    }

    /**
     * Prints why an input is refused, on one line of the command's error stream.
     *
     * @return the usage exit code, {@link CnlCommand#USAGE}
     */
    static int refuse(CommandSpec spec, String message) {
        Cli.warn(spec, Cli.firstLine(message));
        return CnlCommand.USAGE;
    }
}
