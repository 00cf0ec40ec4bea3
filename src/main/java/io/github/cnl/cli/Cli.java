package io.github.cnl.cli;


import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.OutputDirectory;
import io.github.cnl.experiment.Progress;
import io.github.cnl.experiment.ShardSpec;
import io.github.cnl.figures.FigureWriter;
import io.github.cnl.figures.SpatialArmFigure;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmPictures;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.EpisodeParameters;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.logging.Level;
import java.util.logging.Logger;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;

/** Helpers shared by the commands. */
public final class Cli {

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
     * The output directory of a command: {@code --out} if given, else {@code cnl-<command>} in the
     * working directory, so that no command writes into the committed {@code experiments/} unless
     * told to.
     */
    static Path out(CommandSpec spec, Path out) {
        return out != null ? out : Path.of(defaultOut(spec.name()));
    }

    /** The default output directory's name of a command. */
    static String defaultOut(String command) {
        return "cnl-" + command;
    }

    /** Reads {@code --shard i/N}. */
    static ShardSpec shard(String text) {
        try {
            return ShardSpec.parse(text);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--" + e.getMessage(), e);
        }
    }

    /**
     * Checks a thread count.
     *
     * @param spec the command, for its usage errors
     * @param threads the count asked for
     * @throws picocli.CommandLine.ParameterException if {@code threads < 1}
     */
    public static void checkThreads(CommandSpec spec, int threads) {
        if (threads < 1) {
            throw usage(spec, "--threads must be >= 1, got " + threads);
        }
    }

    /**
     * {@return progress on the command's error stream: a bar on a terminal, a line every few seconds
     *     elsewhere, nothing when quiet}
     *
     * @param spec the command, for its error stream
     * @param quiet whether to show nothing
     */
    public static Progress progress(CommandSpec spec, boolean quiet) {
        PrintWriter err = spec.commandLine().getErr();
        Progress.Style style = quiet ? Progress.Style.NONE
                : Progress.terminalAttached() ? Progress.Style.BAR : Progress.Style.LINES;
        return new Progress(err, style, System::nanoTime, spec.name());
    }

    /**
     * When quiet, raises the level of java.util.logging's root logger to WARNING (the figures' INFO
     * notes are silenced) until closed.
     *
     * @param quiet whether to silence
     * @return what restores the level
     */
    static AutoCloseable quietLogging(boolean quiet) {
        Logger root = Logger.getLogger("");
        Level before = root.getLevel();
        if (quiet) {
            root.setLevel(Level.WARNING);
        }
        return () -> root.setLevel(before);
    }

    /** Draws the figures of the sweep in {@code in} into {@code target} and prints where they are. */
    static void drawFigures(CommandSpec spec, FigureWriter figures, Path in, Path target)
            throws IOException {
        OutputDirectory.prepare(target);
        List<Path> files = figures.write(in, target);
        PrintWriter out = spec.commandLine().getOut();
        out.println("figures:  " + target + " (" + files.size() + " files)");
        out.flush();
    }

    /**
     * Draws one learnt arm of the given episode into {@code target} (see {@link ArmPictures}).
     *
     * @param spec the command, for its output stream
     * @param parameters the episode to draw
     * @param target the directory
     * @param prefix the files' name prefix
     * @throws IOException if a file cannot be written
     */
    static void drawArm(CommandSpec spec, EpisodeParameters parameters, Path target, String prefix)
            throws IOException {
        List<Path> files = ArmPictures.write(parameters, target, prefix);
        PrintWriter out = spec.commandLine().getOut();
        out.println("arm:      " + target.resolve(prefix + "-*") + " (" + files.size() + " files)");
        out.flush();
    }

    /**
     * Draws several learnt arms into {@code target} with one colour scale of confidence
     * ({@link ArmPictures#write(List, Path, List)}).
     *
     * @param spec the command, for its output stream
     * @param parameters the episodes to run and draw
     * @param target the directory
     * @param prefixes the files' name prefix of each episode
     * @throws IOException if a file cannot be written
     */
    static void drawArms(CommandSpec spec, List<EpisodeParameters> parameters, Path target, List<String> prefixes)
            throws IOException {
        List<Path> files = ArmPictures.write(parameters.stream().map(ArmPictures::picture).toList(), target, prefixes);
        PrintWriter out = spec.commandLine().getOut();
        for (String prefix : prefixes) {
            out.println("arm:      " + target.resolve(prefix + "-*") + " (" + files.size() / prefixes.size() + " files)");
        }
        out.flush();
    }

    /** Draws the picture of a planar sweep row's learnt arm ({@link ArmStudies#picture}) into {@code target}. */
    static void drawArm(CommandSpec spec, Cell cell, long seed, Path target, String prefix) throws IOException {
        List<Path> files = ArmPictures.write(ArmStudies.picture(cell, seed), target, prefix);
        PrintWriter out = spec.commandLine().getOut();
        out.println("arm:      " + target.resolve(prefix + "-*") + " (" + files.size() + " files)");
        out.flush();
    }

    /** Runs a spatial cell's episode in detail and draws its 3-D arm picture into {@code dir/name}. */
    static void drawSpatialArm(CommandSpec spec, Cell cell, long seed, Path dir, String name)
            throws IOException {
        io.github.cnl.tasks.Episode episode = ArmStudies.episode(cell, seed);
        io.github.cnl.tasks.EpisodeTrace trace = episode.trace();
        OutputDirectory.prepare(dir);
        Path png = dir.resolve(name);
        SpatialArmFigure.of((io.github.cnl.tasks.arm.ArmTask) episode.task(), trace,
                6, "k_N = " + cell.get(ArmAxes.NEIGHBORHOOD)).build().write(png);
        PrintWriter out = spec.commandLine().getOut();
        out.println("arm:      " + png);
        out.flush();
    }

    /**
     * Writes a note on the error stream unless quiet.
     *
     * @param spec the command, for its error stream and name
     * @param quiet whether to write nothing
     * @param message the note
     */
    public static void note(CommandSpec spec, boolean quiet, String message) {
        if (!quiet) {
            warn(spec, message);
        }
    }

    /**
     * Writes a note on the error stream, quiet or not: what was repaired or kept.
     *
     * @param spec the command, for its error stream and name
     * @param message the note
     */
    public static void warn(CommandSpec spec, String message) {
        PrintWriter err = spec.commandLine().getErr();
        err.println(spec.qualifiedName() + ": " + message);
        err.flush();
    }

    /**
     * {@return {@code episodes: } for {@code .../episodes.csv}: a file's name without {@code .csv},
     *     padded, for listings}
     *
     * @param file the file
     */
    public static String label(Path file) {
        String name = file.getFileName().toString().replaceFirst("\\.csv$", "") + ":";
        return name + " ".repeat(Math.max(1, 10 - name.length()));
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
