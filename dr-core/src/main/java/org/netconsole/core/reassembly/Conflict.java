package org.netconsole.core.reassembly;

/**
 * Copies of one line that differ byte-wise.
 *
 * @param seq       unwrapped lineSeq
 * @param copies    how many copies arrived
 * @param variants  how many distinct contents among them
 * @param keptVotes copies agreeing with the kept content
 * @param byMajority true if the kept content had a strict majority, false if the first-arrived copy won a tie
 */
public record Conflict(long seq, int copies, int variants, int keptVotes, boolean byMajority) {}
