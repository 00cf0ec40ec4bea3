package io.github.cnl.experiment;

import java.io.Closeable;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * The exclusive right to write into an output directory: an operating-system lock on the file
 * {@value #NAME} in it, held until {@link #close()}. The operating system releases the lock of a
 * process that dies, so a killed run never blocks the next one; a second writer, in another process
 * or in this one, is refused at once. The file stays (empty but for the holder's process id): removing
 * it on release would let a late writer lock a file no longer in the directory. A lock file is never
 * followed: a symbolic link in its place, or a file that is not a lock file (one with other names,
 * or holding anything but a process id), is refused and left untouched.
 *
 * <p>An operating-system lock belongs to a process, and POSIX drops all of a process's locks on a
 * file when any of its descriptors of that file is closed; so the directories this process holds
 * are also kept in one process-wide set, checked before the lock file is ever opened a second time.
 * That set mirrors the operating system's own lock table for this process; it is the only
 * process-wide state of the engine.
 */
public final class DirectoryLock implements Closeable {

    /** The lock file's name. */
    public static final String NAME = ".cnl-lock";

    private static final Set<Path> HELD_HERE = ConcurrentHashMap.newKeySet();

    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;

    private DirectoryLock(Path file, FileChannel channel, FileLock lock) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
    }

    /**
     * Locks a prepared output directory, or removes it again if it was created for this and cannot
     * be locked.
     *
     * @param out the prepared output directory
     * @return the held lock
     * @throws IllegalArgumentException if another writer holds the directory or the lock cannot be
     *     taken (the message says which)
     */
    public static DirectoryLock claim(OutputDirectory out) {
        try {
            return acquire(out.path());
        } catch (IllegalStateException | IOException e) {
            out.discardIfCreated();
            throw new IllegalArgumentException(e.getMessage(), e);
        }
    }

    /**
     * Takes the lock of a directory that exists.
     *
     * @param dir the directory
     * @return the lock
     * @throws IllegalStateException if another writer holds it
     * @throws IOException if the lock file cannot be created or written, is a symbolic link or is
     *     not a lock file (it holds something else), which is then left untouched
     */
    public static DirectoryLock acquire(Path dir) throws IOException {
        return lock(dir.toAbsolutePath().normalize().resolve(NAME), dir.toString(), "use another --out");
    }

    /**
     * Takes the lock of one file, for a command that replaces that file alone: the lock file
     * {@code .<name>.cnl-lock} beside it, which stays (as {@value #NAME} does in a directory).
     *
     * @param target the file to be replaced; its directory exists
     * @return the lock
     * @throws IllegalStateException if another writer holds it
     * @throws IOException as {@link #acquire}
     */
    public static DirectoryLock beside(Path target) throws IOException {
        Path absolute = target.toAbsolutePath().normalize();
        Path name = absolute.getFileName();
        if (name == null) {
            throw new IOException(target + " names no file");
        }
        return lock(absolute.resolveSibling("." + name + NAME), target.toString(), "give another file");
    }

    /**
     * Takes a shared lock of a directory that another command reads (the inputs of {@code merge}):
     * refused while a writer holds it, and a writer is refused while it is held. The lock file is
     * neither created nor written, so a read-only directory can be read; without a lock file no
     * writer ever held the directory, and nothing is locked.
     *
     * @param dir the directory
     * @return the lock, to be closed after reading
     * @throws IllegalStateException if a writer holds it
     * @throws IOException if the lock file cannot be opened or is a symbolic link
     */
    public static DirectoryLock shared(Path dir) throws IOException {
        Path file = dir.toAbsolutePath().normalize().resolve(NAME);
        if (!HELD_HERE.add(file)) {
            throw inUse(dir.toString(), file, "this process", "merge it once that run is done");
        }
        try {
            if (Files.isSymbolicLink(file)) {
                throw notALockFile(file, "is a symbolic link", "merge a copy of the directory");
            }
            if (!Files.exists(file, LinkOption.NOFOLLOW_LINKS)) {
                return new DirectoryLock(file, null, null);
            }
            FileChannel channel = FileChannel.open(file, StandardOpenOption.READ, LinkOption.NOFOLLOW_LINKS);
            FileLock lock;
            try {
                lock = channel.tryLock(0, Long.MAX_VALUE, true);
            } catch (OverlappingFileLockException e) {
                lock = null;
            } catch (IOException | RuntimeException e) {
                channel.close();
                throw e;
            }
            if (lock == null) {
                String holder = holder(channel);
                channel.close();
                throw inUse(dir.toString(), file, holder, "merge it once that run is done");
            }
            return new DirectoryLock(file, channel, lock);
        } catch (IOException | RuntimeException e) {
            HELD_HERE.remove(file);
            throw e;
        }
    }

    private static DirectoryLock lock(Path file, String what, String instead) throws IOException {
        if (!HELD_HERE.add(file)) {
            throw inUse(what, file, "this process", instead);
        }
        try {
            if (Files.isSymbolicLink(file)) {
                throw notALockFile(file, "is a symbolic link", instead);
            }
            FileChannel channel;
            try {
                channel = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ,
                        StandardOpenOption.WRITE, LinkOption.NOFOLLOW_LINKS);
            } catch (FileSystemException e) {
                if (Files.isSymbolicLink(file)) {
                    throw notALockFile(file, "is a symbolic link", instead);
                }
                throw e;
            }
            FileLock lock;
            try {
                lock = channel.tryLock();
            } catch (OverlappingFileLockException e) {
                lock = null;
            } catch (IOException | RuntimeException e) {
                channel.close();
                throw e;
            }
            if (lock == null) {
                String holder = holder(channel);
                channel.close();
                throw inUse(what, file, holder, instead);
            }
            try {
                checkLockFile(file, channel, instead);
                channel.truncate(0);
                channel.write(ByteBuffer.wrap(Long.toString(ProcessHandle.current().pid())
                        .getBytes(StandardCharsets.UTF_8)), 0);
            } catch (IOException | RuntimeException e) {
                channel.close();
                throw e;
            }
            return new DirectoryLock(file, channel, lock);
        } catch (IOException | RuntimeException e) {
            HELD_HERE.remove(file);
            throw e;
        }
    }

    /**
     * Refuses a file that is not a lock file: one that other names link to (a hard link to a user's
     * file), or that holds anything but a process id.
     */
    private static void checkLockFile(Path file, FileChannel channel, String instead) throws IOException {
        try {
            Object links = Files.getAttribute(file, "unix:nlink", LinkOption.NOFOLLOW_LINKS);
            if (links instanceof Integer n && n > 1) {
                throw notALockFile(file, "has other names (hard links)", instead);
            }
        } catch (UnsupportedOperationException | IllegalArgumentException e) {
            // no link count on this platform: the content check below still applies
        }
        if (channel.size() > MAX_PID_DIGITS || !read(channel).strip().chars().allMatch(Character::isDigit)) {
            throw notALockFile(file, "holds something other than a process id", instead);
        }
    }

    private static final int MAX_PID_DIGITS = 32;

    private static String read(FileChannel channel) throws IOException {
        ByteBuffer buffer = ByteBuffer.allocate(MAX_PID_DIGITS);
        while (buffer.hasRemaining() && channel.read(buffer, buffer.position()) > 0) {
            // read the whole (short) file
        }
        return new String(buffer.array(), 0, buffer.position(), StandardCharsets.UTF_8);
    }

    private static IOException notALockFile(Path file, String why, String instead) {
        return new IOException(file + " " + why + ", so it is not a cnl lock file: cnl leaves it untouched;"
                + " remove it, or " + instead);
    }

    private static String holder(FileChannel channel) {
        try {
            String pid = channel.size() > MAX_PID_DIGITS ? "" : read(channel).strip();
            return pid.isEmpty() || !pid.chars().allMatch(Character::isDigit) ? "another process" : "process " + pid;
        } catch (IOException e) {
            return "another process";
        }
    }

    private static IllegalStateException inUse(String what, Path file, String who, String instead) {
        return new IllegalStateException(what + " is in use by another cnl run (" + who + " holds " + file
                + "): wait for it to finish, or " + instead);
    }

    /** Releases the lock. */
    @Override
    public void close() throws IOException {
        try {
            if (lock != null) {
                lock.release();
            }
        } finally {
            try {
                if (channel != null) {
                    channel.close();
                }
            } finally {
                HELD_HERE.remove(file);
            }
        }
    }
}
