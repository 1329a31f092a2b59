// The delay-stream controller's mutations (docs/rtl.md, "Mutations"): the values of its
// mutation_i pin, built with HSVSIM_MUTANTS only. Included by rtl/delay_stream.sv and its
// writer and reader, which each use their own (hence the waiver).
/* verilator lint_off UNUSEDPARAM */
localparam logic [7:0] MutOffByOneHead = 8'd1;  // the head wraps one byte after the ring's end
localparam logic [7:0] MutStuckWriteValid = 8'd2;  // mw_valid_o up a cycle after the last beat
localparam logic [7:0] MutOverrunsByABeat = 8'd3;  // an entry fits with 16 bytes too few
localparam logic [7:0] MutFreesABeatTooMany = 8'd4;  // a read frees 16 bytes more than its entry
localparam logic [7:0] MutCountsWritesTwice = 8'd5;  // the written bytes counted twice
localparam logic [7:0] MutIgnoresReady = 8'd6;  // mw, mr_req and rsp move on without ready
/* verilator lint_on UNUSEDPARAM */
