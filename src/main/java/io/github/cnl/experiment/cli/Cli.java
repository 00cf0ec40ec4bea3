package io.github.cnl.experiment.cli;

import io.github.cnl.tasks.arm.ExperienceParameters;
import io.github.cnl.experiment.ArmPictures;

import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.Progress;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;

/** Helpers shared by the commands. */
final class Cli {

    private Cli() {
    }

    /** A usage error for a rejected value: picocli prints it on one line and exits with 2. */
    static ParameterException usage(CommandSpec spec, IllegalArgumentException e) {
        return new ParameterException(spec.commandLine(), e.getMessage(), e);
    }

    /** A usage error with a message. */
    static ParameterException usage(CommandSpec spec, String message) {
        return new ParameterException(spec.commandLine(), message);
    }

    /**
     * Checks that a required output directory was given. Checked here rather than by picocli so that an
     * unknown option is reported before a missing one.
     */
    static Path requireOut(CommandSpec spec, Path out) {
        if (out == null) {
            throw usage(spec, "missing required option --out=DIR");
        }
        return out;
    }

    /** Checks a thread count. */
    static void checkThreads(CommandSpec spec, int threads) {
        if (threads < 1) {
            throw usage(spec, "--threads must be >= 1, got " + threads);
        }
    }

    /** A progress bar on the command's error stream, drawn only on a terminal and when not quiet. */
    static Progress progress(CommandSpec spec, boolean quiet) {
        PrintWriter err = spec.commandLine().getErr();
        return new Progress(err, !quiet && Progress.terminalAttached(), System::nanoTime);
    }

    /** Draws the figures of the sweep in {@code in} into {@code target} and prints where they are. */
    static void drawFigures(CommandSpec spec, FigureWriter figures, Path in, Path target)
            throws IOException {
        OutputDirectory.create(target);
        List<Path> files = figures.write(in, target);
        PrintWriter out = spec.commandLine().getOut();
        out.println("figures:  " + target + " (" + files.size() + " files)");
        out.flush();
    }

    /**
     * Draws one learnt arm of the given experience into {@code target} (see {@link ArmPictures}).
     *
     * @param spec the command, for its output stream
     * @param parameters the experience to draw
     * @param target the directory
     * @param prefix the files' name prefix
     * @throws IOException if a file cannot be written
     */
    static void drawArm(CommandSpec spec, ExperienceParameters parameters, Path target, String prefix)
            throws IOException {
        List<Path> files = ArmPictures.write(parameters, target, prefix);
        PrintWriter out = spec.commandLine().getOut();
        out.println("arm:      " + target.resolve(prefix + "-*") + " (" + files.size() + " files)");
        out.flush();
    }

    /** A note on the error stream unless quiet. */
    static void note(CommandSpec spec, boolean quiet, String message) {
        if (!quiet) {
            PrintWriter err = spec.commandLine().getErr();
            err.println(message);
            err.flush();
        }
    }

    /** The first line of a message, so that every error takes one line. */
    static String firstLine(String message) {
        if (message == null || message.isBlank()) {
            return "failed";
        }
        int newline = message.indexOf('\n');
        return (newline < 0 ? message : message.substring(0, newline)).strip();
    }
}
